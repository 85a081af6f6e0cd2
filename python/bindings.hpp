// Private to the Python module `fr9dof` (python/, docs/python.md): what its topic files share.
//
// The module is split like the headers it binds; module.cpp's PYBIND11_MODULE calls the
// bind_* functions below in this order (the order matters: a signature shows a Python class
// name only for the classes bound before it):
//   errors.cpp     bind_errors      fr9dof.Error and its subclasses, the exception translator
//   units.cpp      bind_units       quantities, dofs, rms_units, from_si_factors
//   parameters.cpp bind_parameters  sample_car, sample_track, parameters, fr9dof_grid
//   study.cpp      bind_study       Study, load, loads (io/study.hpp, io/config.hpp)
//   analysis.cpp   bind_analysis    Response, SpeedResult, analyse, results_json (analysis.hpp)
//   stability.cpp  bind_stability   Mode, Modes, modes, CriticalSpeed, critical_speed, *_json
//   sweep.cpp      bind_sweep       SweepResult, sweep (sweep.hpp, io/sweep_output.hpp)
//   optimize.cpp   bind_optimize    optimize (optimize.hpp, io/optimize.hpp)
//   sensitivity.cpp bind_sensitivity sensitivity (sensitivity.hpp, io/sensitivity.hpp)
//   labels.cpp     bind_labels      to_pandas/to_xarray (Python code attached to the classes)
// Results of the core are moved once into a heap object owned by a Python object; their
// tables are returned as read-only NumPy views of it (no copy). The GIL is released while the
// library computes. Every number in and out is in the study's unit system (docs/python.md
// "Units"). Everything here has hidden visibility (python/CMakeLists.txt).
#pragma once

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <fr9dof/fr9dof.hpp>
#include <fr9dof/io/io.hpp>
#include <fr9dof/io/track.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace fr9dof::python {

namespace py = pybind11;

// ---------------------------------------------------------------------------------------
// The topics (one file each, called from module.cpp in this order)

void bind_errors(py::module_& m);
void bind_units(py::module_& m);
void bind_parameters(py::module_& m);
void bind_study(py::module_& m);
void bind_analysis(py::module_& m);
void bind_stability(py::module_& m);
void bind_sweep(py::module_& m);
void bind_optimize(py::module_& m);
void bind_sensitivity(py::module_& m);
void bind_labels(py::module_& m);

// ---------------------------------------------------------------------------------------
// Units (units.cpp)

/// "SI" or "US" exactly, as the CLI's configs write them; ValueError otherwise.
UnitSystem parse_unit_system(const std::string& s);
/// A `units` argument: "SI", "US" or a Study (its unit system); TypeError otherwise.
UnitSystem unit_system_of(py::handle h);

/// "alignment" or "crosslevel"; ValueError otherwise.
TrackInput parse_input(const std::string& s);
/// (16,) factors from SI to `us` of the RMS columns (io::rms_from_si_multiplier).
py::array rms_multipliers(TrackInput input, UnitSystem us);
/// (16,) factors from SI to `us` of the PSD columns (io::spectrum_from_si_multiplier).
py::array psd_multipliers(TrackInput input, UnitSystem us);

// ---------------------------------------------------------------------------------------
// NumPy views and arrays

template <class T>
py::array readonly_view(const T* data, std::vector<py::ssize_t> shape,
                        std::vector<py::ssize_t> strides, py::handle base) {
    py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, base);
    a.attr("flags").attr("writeable") = false;
    return a;
}

template <class T>
py::array vector_view(const T* data, std::size_t n, py::handle base) {
    return readonly_view(data, {py::ssize_t(n)}, {py::ssize_t(sizeof(T))}, base);
}

/// A column-major Table as an (rows, Cols) array with Fortran strides (no copy).
template <class T, int Cols>
py::array table_view(const Table<T, Cols>& t, py::handle base) {
    return readonly_view(t.data(), {py::ssize_t(t.rows()), py::ssize_t(Cols)},
                         {py::ssize_t(sizeof(T)), py::ssize_t(sizeof(T) * t.rows())}, base);
}

/// A std::vector moved into a capsule that owns it: the array's memory, no copy.
template <class T>
py::array_t<T> owned_array(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
    auto* heap = new std::vector<T>(std::move(v));
    py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>(std::move(shape), heap->data(), owner);
}

template <class T, int R, int C>
py::array fixed_view(const FixedMatrix<T, R, C>& m, py::handle base) {
    return readonly_view(m.data.data(), {R, C}, {py::ssize_t(sizeof(T)), py::ssize_t(sizeof(T) * R)},
                         base);
}

/// What a value is, for a TypeError: "str '40'", "int 3", "float 2.5", "list", "NoneType".
std::string describe(py::handle h);

/// A number argument (int, float or a NumPy number; not bool, not str), else a TypeError
/// naming the argument and the type expected: "speed: expected a number [ft/s], got str '40'".
double number_arg(py::handle h, const std::string& name, const std::string& unit);

/// A number or a one-dimensional sequence of numbers (ints or floats: no strings, bools or
/// objects) as a vector; TypeError/ValueError naming the argument `name` and, for a
/// sequence, the first element that is not a number.
std::vector<double> array_to_vector(py::handle h, const std::string& name,
                                    const std::string& unit);

// ---------------------------------------------------------------------------------------
// Studies (study.cpp, parameters.cpp)

/// Throws one located data error (InputError in Python).
[[noreturn]] void input_error(const std::string& where, const std::string& message);

/// The parameter of a JSON pointer (InputError naming fr9dof.parameters() when unknown).
const io::ParameterLeaf& leaf_of(const std::string& path);

/// The study's source for messages ("<study>" when it has none).
std::string source_name(const io::Study& s);

/// Every problem of a study's car, track, speeds and grid, located as a config's would be
/// ("SOURCE: /car_body/mass: value -1 slug must be > 0"); throws io::IoErrors. Speeds or a
/// grid that came from the call's own arguments are located there: speeds_argument names
/// the argument ("speeds": "argument speeds[0]: ...", "speed": "argument speed: ...") and
/// grid_argument says the grid is the call's `grid=` ("argument grid: ...").
void check_study(const io::Study& s, const std::vector<double>& speeds_si,
                 const std::vector<double>& f_hz, const char* speeds_argument = nullptr,
                 bool grid_argument = false);

/// A `speeds=` argument [study units] in SI; the study's speeds when None.
std::vector<double> speeds_si_of(const io::Study& s, const std::optional<py::object>& speeds);

/// A `grid=` argument [Hz]; the study's grid when None.
std::vector<double> grid_of(const io::Study& s, const std::optional<py::object>& grid);

/// The study's analysis options, with a `formulation=` override ("fr9dof" or "corrected").
AnalysisOptions analysis_options(const io::Study& s, const std::optional<std::string>& formulation);

/// The car's and/or the track's parameters as {JSON pointer: value} in `us`.
py::dict params_dict(const VehicleParams* v, const TrackPsdParams* t, UnitSystem us);

/// The `study` argument of the module's functions: a fr9dof.Study. Anything else is a
/// TypeError in the module's words ("study: expected a fr9dof.Study, got str 'hopper.json':
/// fr9dof.load('hopper.json') reads a config or a deck"), not pybind11's "incompatible
/// function arguments" listing (type_caster<StudyArg> below; the functions taking one are not
/// overloaded, so the error cannot hide another overload).
struct StudyArg {
    const io::Study* study = nullptr;
    operator const io::Study&() const noexcept { return *study; }  // NOLINT: implicit by design
};

/// The TypeError for a `study` argument that is not a Study.
[[noreturn]] void study_type_error(py::handle h);

// ---------------------------------------------------------------------------------------
// Typed arguments that name themselves (type_caster<Arg> below)

/// The module's TypeError for an argument of the wrong type: "NAME: expected EXPECTED, got
/// DESCRIPTION" (describe()), as the CLI names an option and the rule it breaks.
[[noreturn]] void argument_type_error(const char* name, const char* expected, py::handle got);

/// True where pybind11 would cast `h` to T but the CLI's strictness refuses it: a bool (or
/// numpy.bool_) for a number, a float for an int, anything but True/False (or numpy.bool_)
/// for a bool, bytes for a str.
template <class T>
bool refused_for(py::handle h) {
    if constexpr (std::is_arithmetic_v<T>) {
        const bool is_bool = py::isinstance<py::bool_>(h) ||
                             py::isinstance(h, py::module_::import("numpy").attr("bool_"));
        if constexpr (std::is_same_v<T, bool>) return !is_bool;
        // An int takes what has __index__ (int, NumPy integers), not a float truncated.
        else if constexpr (std::is_integral_v<T>)
            return is_bool || PyIndex_Check(h.ptr()) == 0;
        else
            return is_bool;
    } else if constexpr (std::is_same_v<T, std::string>) {
        return !py::isinstance<py::str>(h);  // bytes too: pybind11 would decode them
    } else {
        return false;
    }
}

/// An argument of type T that, when a call passes something else, raises the module's
/// TypeError naming it (Tag::name) and what it takes (Tag::expected) instead of pybind11's
/// "incompatible function arguments" listing. Its signature is T's (the docstrings and the
/// stubs read `formulation: Optional[str]`). Every function and method of the module takes
/// its arguments as Arg, StudyArg or py::object checked by hand (number_arg,
/// array_to_vector, unit_system_of); tests/python/test_argument_types.py tries each one.
/// None of them is overloaded, so the error cannot hide another overload.
template <class T, class Tag>
struct Arg {
    T value;
    const T& operator*() const noexcept { return value; }
    const T* operator->() const noexcept { return &value; }
};

/// The same for an object of a bound class, taken by reference (no copy).
template <class T, class Tag>
struct RefArg {
    const T* object = nullptr;
    const T& operator*() const noexcept { return *object; }
};

/// Declares the tag of an argument: its name and what it takes, as the error writes them.
#define FR9DOF_PY_ARG(Tag, NAME, EXPECTED)                \
    struct Tag {                                          \
        static constexpr const char* name = NAME;         \
        static constexpr const char* expected = EXPECTED; \
    }

FR9DOF_PY_ARG(FormulationTag, "formulation", "\"fr9dof\" or \"corrected\" (str)");
FR9DOF_PY_ARG(ThreadsTag, "threads", "an int >= 0 (0: every CPU)");

/// `formulation=` of the analyses: None (the study's) or "fr9dof"/"corrected".
using FormulationArg = std::optional<Arg<std::string, FormulationTag>>;
/// `threads=`: an int >= 0.
using ThreadsArg = Arg<unsigned, ThreadsTag>;

/// The study's analysis options, with a `formulation=` override.
AnalysisOptions analysis_options(const io::Study& s, const FormulationArg& formulation);

}  // namespace fr9dof::python

namespace pybind11::detail {
template <>
struct type_caster<fr9dof::python::StudyArg> {
    PYBIND11_TYPE_CASTER(fr9dof::python::StudyArg, const_name("fr9dof.Study"));
    bool load(handle src, bool convert) {
        make_caster<const fr9dof::io::Study&> inner;
        // None loads as a null pointer (pybind11's generic caster, convert mode): refused here.
        if (src.is_none() || !inner.load(src, convert)) fr9dof::python::study_type_error(src);
        value.study = &cast_op<const fr9dof::io::Study&>(inner);
        return true;
    }
};

template <class T, class Tag>
struct type_caster<fr9dof::python::Arg<T, Tag>> {
    using Value = fr9dof::python::Arg<T, Tag>;
    PYBIND11_TYPE_CASTER(Value, make_caster<T>::name);
    bool load(handle src, bool convert) {
        make_caster<T> inner;
        if (fr9dof::python::refused_for<T>(src) || !inner.load(src, convert))
            fr9dof::python::argument_type_error(Tag::name, Tag::expected, src);
        value.value = cast_op<T&&>(std::move(inner));
        return true;
    }
};

template <class T, class Tag>
struct type_caster<fr9dof::python::RefArg<T, Tag>> {
    using Value = fr9dof::python::RefArg<T, Tag>;
    PYBIND11_TYPE_CASTER(Value, make_caster<const T&>::name);
    bool load(handle src, bool convert) {
        make_caster<const T&> inner;
        if (src.is_none() || !inner.load(src, convert))
            fr9dof::python::argument_type_error(Tag::name, Tag::expected, src);
        value.object = &cast_op<const T&>(inner);
        return true;
    }
};
}  // namespace pybind11::detail
