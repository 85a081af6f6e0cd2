// The Python module `fr9dof` (docs/python.md): the core library and the I/O library from
// NumPy. Results of the core are moved once into a heap object owned by a Python object;
// their tables are returned as read-only NumPy views of it (no copy), so that a
// SpeedResult's arrays live as long as any view of them. The GIL is released while the
// library computes. Errors of the libraries become Python exceptions with their places.
#include <pybind11/complex.h>
#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <complex>
#include <exception>
#include <limits>
#include <fr9dof/fr9dof.hpp>
#include <fr9dof/io/io.hpp>
#include <fr9dof/io/track.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "../lib/detail/parallel.hpp"  // the library's one thread pool (header only)

namespace py = pybind11;
using namespace fr9dof;

namespace {

// ---------------------------------------------------------------------------------------
// Exceptions: classes defined in Python at import (see kExceptionsPy), raised with attributes.

py::handle g_error, g_input_error, g_no_input_error, g_singular_error;

const char* const kExceptionsPy = R"PY(
class Error(RuntimeError):
    """Base class of every error of fr9dof (C++ fr9dof::Error)."""

class InputError(Error, ValueError):
    """A bad config, deck, parameter, speed or grid.

    Attributes: where (the place of the first problem: "FILE:LINE:COL", "FILE: /json/pointer",
    a parameter pointer or ""), errors (every problem, located, as the CLI prints them),
    code (the sysexits code the CLI exits with: 65 data, 66 no input, 64 usage),
    problems (list of (parameter, value, rule); value in the study's units when a study is
    concerned, else SI)."""
    def __init__(self, message, where="", errors=None, code=65, problems=None):
        super().__init__(message)
        self.where = where
        self.errors = list(errors) if errors else [message]
        self.code = code
        self.problems = list(problems) if problems else []

class NoInputError(InputError, FileNotFoundError):
    """An input file that is missing or unreadable (code 66)."""

class SingularSystemError(Error, ArithmeticError):
    """A singular system matrix; attribute frequency_hz [Hz] (inf for a singular M)."""
    def __init__(self, message, frequency_hz=float("nan")):
        super().__init__(message)
        self.frequency_hz = frequency_hz
)PY";

void translate(std::exception_ptr p) {
    auto set = [](py::handle cls, const std::string& message, py::dict kw) {
        py::object exc = cls(message, **kw);
        PyErr_SetObject(cls.ptr(), exc.ptr());
    };
    try {
        std::rethrow_exception(p);
    } catch (const io::IoErrors& e) {
        py::list errors;
        for (const auto& err : e.errors()) errors.append(err.located());
        py::dict kw;
        kw["where"] = e.errors().empty() ? std::string() : e.errors().front().where();
        kw["errors"] = errors;
        kw["code"] = 65;
        const std::string msg = e.errors().size() > 1
                                    ? std::string(e.what()) + " (and " +
                                          std::to_string(e.errors().size() - 1) + " more)"
                                    : std::string(e.what());
        set(g_input_error, msg, kw);
    } catch (const io::IoError& e) {
        py::dict kw;
        kw["where"] = e.where();
        kw["errors"] = py::make_tuple(e.located());
        kw["code"] = static_cast<int>(e.code());
        set(e.code() == io::no_input ? g_no_input_error : g_input_error, e.located(), kw);
    } catch (const InvalidParameter& e) {
        py::list errors, problems;
        for (const auto& pr : e.problems()) {
            errors.append(pr.field + ": value " + py::repr(py::float_(pr.value)).cast<std::string>() +
                          " [SI] " + pr.rule);
            problems.append(py::make_tuple(pr.field, pr.value, pr.rule));
        }
        py::dict kw;
        kw["where"] = e.problems().empty() ? std::string() : e.problems().front().field;
        kw["errors"] = errors;
        kw["problems"] = problems;
        set(g_input_error, e.what(), kw);
    } catch (const SingularSystem& e) {
        py::dict kw;
        kw["frequency_hz"] = e.frequency_hz();
        set(g_singular_error, e.what(), kw);
    } catch (const Error& e) {
        set(g_error, e.what(), py::dict());
    }
}

// ---------------------------------------------------------------------------------------
// Units

std::string shortest(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

UnitSystem unit_system_of(py::handle h);

UnitSystem parse_unit_system(const std::string& s) {
    std::string u = s;
    std::transform(u.begin(), u.end(), u.begin(), ::toupper);
    if (u == "SI") return UnitSystem::SI;
    if (u == "US") return UnitSystem::US;
    throw py::value_error("unit system \"" + s + "\": expected \"SI\" or \"US\"");
}

UnitSystem unit_system_of(py::handle h) {
    if (py::isinstance<io::Study>(h)) return h.cast<const io::Study&>().unit_system;
    if (py::isinstance<py::str>(h)) return parse_unit_system(h.cast<std::string>());
    throw py::type_error("units: expected \"SI\", \"US\" or a Study");
}

std::string unit_name(Dimension d, UnitSystem us) {
    if (d == Dimension::dimensionless) return "rad";  // angles; results.json's convention
    return std::string(unit_label(d, us));
}

Dimension track_dimension(TrackInput input) {
    return input == TrackInput::alignment ? Dimension::length : Dimension::dimensionless;
}
Dimension column_dimension(int c, TrackInput input) {
    return c == kTrackInputColumn ? track_dimension(input) : quantity_dimension(c);
}

std::vector<std::string> column_names() {
    std::vector<std::string> out;
    for (const auto& n : quantity_names()) out.emplace_back(n);
    out.emplace_back("track_input");
    return out;
}

TrackInput parse_input(const std::string& s) {
    if (s == "alignment") return TrackInput::alignment;
    if (s == "crosslevel") return TrackInput::crosslevel;
    throw py::value_error("input \"" + s + "\": expected \"alignment\" or \"crosslevel\"");
}

// ---------------------------------------------------------------------------------------
// NumPy views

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

std::vector<double> array_to_vector(py::handle h) {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
    if (!a) throw py::type_error("expected a sequence of numbers");
    if (a.ndim() > 1) throw py::value_error("expected a one-dimensional sequence of numbers");
    if (a.ndim() == 0) return {a.data()[0]};
    return std::vector<double>(a.data(), a.data() + a.size());
}

// ---------------------------------------------------------------------------------------
// Studies

[[noreturn]] void input_error(const std::string& where, const std::string& message) {
    throw io::IoErrors({io::IoError(io::data_error, where, message)});
}

const io::ParameterLeaf& leaf_of(const std::string& path) {
    const io::ParameterLeaf* leaf = io::find_parameter(path);
    if (leaf == nullptr)
        input_error(path, "unknown parameter \"" + path +
                              "\" (the JSON pointers of a config, e.g. /car_body/mass; "
                              "fr9dof.parameters() lists them)");
    return *leaf;
}

std::string source_name(const io::Study& s) {
    return s.source.empty() ? std::string("<study>") : s.source.string();
}

/// Every problem of a study's car, track, speeds and grid, located as a config's would be
/// ("SOURCE: /car_body/mass: value -1 slug must be > 0"); throws io::IoErrors.
void check_study(const io::Study& s, const std::vector<double>& speeds_si,
                 const std::vector<double>& f_hz) {
    std::vector<io::IoError> errors;
    const std::string src = source_name(s);
    std::vector<ParameterProblem> problems = s.vehicle.problems();
    for (auto& p : s.track.constants.problems()) problems.push_back(std::move(p));
    for (const auto& p : problems) {
        const io::ParameterLeaf* leaf = io::find_parameter(p.field);
        if (leaf != nullptr) {
            errors.emplace_back(io::data_error, src + ": " + leaf->pointer,
                                "value " + shortest(from_si(p.value, leaf->dimension, s.unit_system)) +
                                    " " + p.rule);
        } else {
            errors.emplace_back(io::data_error, src,
                                p.field + ": value " + shortest(p.value) + " [SI] " + p.rule);
        }
    }
    const std::string unit(unit_label(Dimension::speed, s.unit_system));
    if (speeds_si.empty()) errors.emplace_back(io::data_error, src + ": /speeds", "no speed to compute");
    for (std::size_t i = 0; i < speeds_si.size(); ++i)
        if (!(std::isfinite(speeds_si[i]) && speeds_si[i] > 0))
            errors.emplace_back(io::data_error, src + ": /speeds/" + std::to_string(i),
                                "value " + shortest(from_si(speeds_si[i], Dimension::speed, s.unit_system)) +
                                    " " + unit + " must be > 0");
    try {
        validate_grid(f_hz);
    } catch (const InvalidParameter& e) {
        for (const auto& p : e.problems())
            errors.emplace_back(io::data_error, src + ": /frequency_grid",
                                p.field + ": value " + shortest(p.value) + " Hz " + p.rule);
    } catch (const Error& e) {
        errors.emplace_back(io::data_error, src + ": /frequency_grid", e.what());
    }
    if (errors.empty()) {
        const std::string limit = io::check_evaluation_count(speeds_si.size(), f_hz.size());
        if (!limit.empty()) errors.emplace_back(io::data_error, src, limit);
    }
    if (!errors.empty()) throw io::IoErrors(std::move(errors));
}

std::vector<double> speeds_si_of(const io::Study& s, const std::optional<py::object>& speeds) {
    if (!speeds || speeds->is_none()) return s.speeds;
    std::vector<double> v = array_to_vector(*speeds);
    for (double& x : v) x = to_si(x, Dimension::speed, s.unit_system);
    return v;
}

std::vector<double> grid_of(const io::Study& s, const std::optional<py::object>& grid) {
    if (!grid || grid->is_none()) return s.f_hz;
    return array_to_vector(*grid);
}

AnalysisOptions analysis_options(const io::Study& s, const std::optional<std::string>& formulation) {
    AnalysisOptions a = s.analysis;
    if (formulation) {
        if (*formulation != "fr9dof" && *formulation != "corrected")
            throw py::value_error("formulation \"" + *formulation +
                                  "\": expected \"fr9dof\" or \"corrected\"");
        a.model = io::model_options_with_override(s, *formulation);
    }
    return a;
}

io::Study new_study(const std::optional<py::dict>& car, const std::optional<py::dict>& track,
                    const std::string& unit_system, const std::optional<py::object>& speeds,
                    const std::optional<py::object>& grid, const std::string& formulation,
                    const std::string& label) {
    io::Study s;
    s.source_kind = "python";
    s.label = label;
    s.unit_system = parse_unit_system(unit_system);
    s.vehicle = sample_hopper_car();
    s.track = TrackSpectra(sample_track());
    if (formulation != "fr9dof" && formulation != "corrected")
        throw py::value_error("formulation \"" + formulation + "\": expected \"fr9dof\" or \"corrected\"");
    s.analysis.model = ModelOptions::for_formulation(
        formulation == "fr9dof" ? Formulation::fr9dof : Formulation::corrected);
    for (const auto* d : {&car, &track}) {
        if (!*d) continue;
        for (auto item : **d) {
            const std::string path = py::str(item.first);
            const io::ParameterLeaf& leaf = leaf_of(path);
            if ((d == &car) != (leaf.vehicle != nullptr))
                input_error(path, d == &car ? "a track parameter in car=" : "a car parameter in track=");
            leaf.set(s, to_si(item.second.cast<double>(), leaf.dimension, s.unit_system));
        }
    }
    s.speeds = (speeds && !speeds->is_none()) ? speeds_si_of(s, speeds)
                                              : std::vector<double>{40.0 * us::foot_m};
    if (grid && !grid->is_none()) {
        s.f_hz = array_to_vector(*grid);
        s.grid.kind = "list";
    } else {
        s.f_hz = fr9dof_grid(s.grid.fstart_hz, s.grid.points_per_decade, s.grid.fstop_hz);
    }
    check_study(s, s.speeds, s.f_hz);
    return s;
}

py::dict params_dict(const VehicleParams* v, const TrackPsdParams* t, UnitSystem us) {
    io::Study s;
    if (v) s.vehicle = *v;
    if (t) s.track.constants = *t;
    py::dict out;
    for (const auto& leaf : io::parameter_leaves()) {
        if ((leaf.vehicle != nullptr && v) || (leaf.track != nullptr && t))
            out[py::str(leaf.pointer)] = from_si(leaf.get(s), leaf.dimension, us);
    }
    return out;
}

// ---------------------------------------------------------------------------------------
// Results

struct Response {
    std::shared_ptr<const SpeedResult> owner;
    TrackInput input;
    const InputResponse& r() const {
        return input == TrackInput::alignment ? owner->alignment : owner->crosslevel;
    }
};

py::array rms_multipliers(TrackInput input, UnitSystem us, int power) {
    std::vector<double> k(kSpectra);
    for (int c = 0; c < kSpectra; ++c)
        k[c] = std::pow(1.0 / si_factor(column_dimension(c, input), us), power);
    return owned_array(std::move(k), {kSpectra});
}

/// Runs fn(i) for i in [0, n) on `threads` threads (0 = all cores): the library's one
/// parallel primitive (lib/detail/parallel.hpp); callers release the GIL.
using fr9dof::detail::parallel_for;

// ---------------------------------------------------------------------------------------
// Sweeps

struct SweepResult {
    io::Study study;
    SweepDefinition definition;
    SweepSummary summary;
    std::size_t shard_index = 0, shard_count = 1;
    std::vector<std::string> rows;  // summary.csv rows, when asked
    bool rows_kept = false;
    py::dict arrays;
    std::vector<std::string> errors;
    std::vector<std::vector<std::pair<std::string, std::string>>> warnings;
};

}  // namespace

PYBIND11_MODULE(fr9dof, m) {
    m.doc() =
        "fr9dof: linear lateral forced response of a rail freight car (9 DOF, successor of "
        "FRA FR9DOF).\n\nInputs that belong to a study (speeds, parameters) are in the study's "
        "unit system (study.unit_system, 'US' or 'SI'); every result is SI (m, rad, N, s, Hz) "
        "with *_in(units) helpers that convert. See docs/python.md.";
    m.attr("__version__") = version_string();

    py::dict ns;
    ns["__name__"] = "fr9dof";
    py::exec(kExceptionsPy, ns, ns);
    for (const char* name : {"Error", "InputError", "NoInputError", "SingularSystemError"}) {
        ns[name].attr("__module__") = "fr9dof";
        m.attr(name) = ns[name];
    }
    g_error = py::object(ns["Error"]).release();
    g_input_error = py::object(ns["InputError"]).release();
    g_no_input_error = py::object(ns["NoInputError"]).release();
    g_singular_error = py::object(ns["SingularSystemError"]).release();
    py::register_exception_translator(translate);

    m.attr("quantities") = column_names();
    m.attr("dofs") = [] {
        std::vector<std::string> v;
        for (const auto& n : dof_names()) v.emplace_back(n);
        return v;
    }();

    // ----------------------------------------------------------------------------- units
    m.def(
        "rms_units",
        [](const std::string& input, py::object units) {
            std::vector<std::string> out;
            const TrackInput in = parse_input(input);
            for (int c = 0; c < kSpectra; ++c)
                out.push_back(unit_name(column_dimension(c, in), unit_system_of(units)));
            return out;
        },
        py::arg("input"), py::arg("units") = "SI",
        "Unit labels of the 16 RMS columns (fr9dof.quantities) of an input ('alignment' or "
        "'crosslevel') in a unit system ('SI', 'US' or a Study). PSDs are in unit^2/Hz, "
        "transfer functions in unit per unit of the track input (the last label).");
    m.def(
        "from_si_factors",
        [](const std::string& input, py::object units) {
            return rms_multipliers(parse_input(input), unit_system_of(units), 1);
        },
        py::arg("input"), py::arg("units"),
        "(16,) multipliers from SI to a unit system for the RMS columns of an input: "
        "value_in_units = value_si * factor (PSDs: factor**2).");

    // ---------------------------------------------------------------------------- sample
    m.def(
        "sample_car",
        [](py::object units) {
            const VehicleParams v = sample_hopper_car();
            return params_dict(&v, nullptr, unit_system_of(units));
        },
        py::arg("units") = "SI",
        "FR9DOF's sample open hopper car (manual ch. 4) as {JSON pointer: value}, in `units` "
        "('SI' default, or 'US').");
    m.def(
        "sample_track",
        [](py::object units) {
            const TrackPsdParams t = sample_track();
            return params_dict(nullptr, &t, unit_system_of(units));
        },
        py::arg("units") = "SI", "The sample run's track spectra as {JSON pointer: value}, in `units`.");
    m.def(
        "parameters",
        [] {
            py::list out;
            for (const auto& leaf : io::parameter_leaves()) {
                py::dict d;
                d["pointer"] = leaf.pointer;
                d["symbol"] = std::string(leaf.symbol);
                d["description"] = std::string(leaf.description);
                d["unit_si"] = std::string(unit_label(leaf.dimension, UnitSystem::SI));
                d["unit_us"] = std::string(unit_label(leaf.dimension, UnitSystem::US));
                d["kind"] = leaf.vehicle ? "car" : "track";
                out.append(d);
            }
            return out;
        },
        "Every scalar parameter: pointer, FR9DOF symbol, description, units (SI and US), kind.");
    m.def(
        "fr9dof_grid",
        [](double fstart, int ppd, double fstop) { return fr9dof_grid(fstart, ppd, fstop); },
        py::arg("fstart_hz") = 0.1, py::arg("points_per_decade") = 40, py::arg("fstop_hz") = 20.0,
        "FR9DOF's frequency grid [Hz] (list).");

    // ----------------------------------------------------------------------------- Study
    py::class_<io::Study> study(m, "Study",
                                "A study: car, track, speeds, grid, formulation and an optional "
                                "sweep. Values are kept in SI; get/set/speeds use the study's unit "
                                "system. Picklable (as its JSON config).");
    study
        .def(py::init(&new_study), py::arg("car") = py::none(), py::arg("track") = py::none(),
             py::kw_only(), py::arg("unit_system") = "SI", py::arg("speeds") = py::none(),
             py::arg("grid") = py::none(), py::arg("formulation") = "corrected",
             py::arg("label") = "",
             "A study from dicts {JSON pointer: value} in `unit_system` (missing parameters "
             "are the sample car's and track's), speeds in `unit_system` (default 40 ft/s), "
             "grid [Hz] (default FR9DOF's 0.1-20 Hz, 40 per decade). Raises InputError.")
        .def_property_readonly("source", [](const io::Study& s) { return s.source.string(); })
        .def_property_readonly("source_kind", [](const io::Study& s) { return s.source_kind; })
        .def_readwrite("label", &io::Study::label)
        .def_property(
            "unit_system", [](const io::Study& s) { return std::string(to_string(s.unit_system)); },
            [](io::Study& s, const std::string& u) { s.unit_system = parse_unit_system(u); },
            "'US' or 'SI': the units of get/set/speeds and of the CLI outputs. Setting it "
            "converts nothing stored (values are SI), only how they are read and written.")
        .def(
            "unit", [](const io::Study& s, const std::string& path) {
                return std::string(unit_label(leaf_of(path).dimension, s.unit_system));
            },
            py::arg("path"), "Unit label of a parameter in the study's unit system ('-' dimensionless).")
        .def(
            "get", [](const io::Study& s, const std::string& path) {
                const auto& leaf = leaf_of(path);
                return from_si(leaf.get(s), leaf.dimension, s.unit_system);
            },
            py::arg("path"), "The value of a parameter (JSON pointer, e.g. '/car_body/mass') in study units.")
        .def(
            "set", [](io::Study& s, const std::string& path, double value) {
                const auto& leaf = leaf_of(path);
                leaf.set(s, to_si(value, leaf.dimension, s.unit_system));
            },
            py::arg("path"), py::arg("value"),
            "Sets a parameter in study units; checked when the study is computed (InputError).")
        .def(
            "parameters",
            [](const io::Study& s) { return params_dict(&s.vehicle, &s.track.constants, s.unit_system); },
            "Every parameter as {JSON pointer: value} in study units.")
        .def_property(
            "speeds",
            [](const io::Study& s) {
                std::vector<double> v;
                for (double x : s.speeds) v.push_back(from_si(x, Dimension::speed, s.unit_system));
                return owned_array(std::move(v), {py::ssize_t(s.speeds.size())});
            },
            [](io::Study& s, py::object v) { s.speeds = speeds_si_of(s, v); },
            "Speeds of the study [ft/s or m/s: study units] (a new array; assign to change).")
        .def_property(
            "f_hz",
            [](const io::Study& s) { return std::vector<double>(s.f_hz); },
            [](io::Study& s, py::object v) {
                std::vector<double> f = array_to_vector(v);
                validate_grid(f);
                s.f_hz = std::move(f);
                s.grid.kind = "list";
            },
            "The frequency grid [Hz] (assign a strictly increasing sequence to change it).")
        .def_property(
            "formulation",
            [](const io::Study& s) { return std::string(to_string(s.analysis.model.formulation)); },
            [](io::Study& s, const std::string& f) { s.analysis = analysis_options(s, f); },
            "'fr9dof' or 'corrected'; setting it takes that formulation's corrections.")
        .def_property(
            "check_stability", [](const io::Study& s) { return s.analysis.check_stability; },
            [](io::Study& s, bool b) { s.analysis.check_stability = b; },
            "Run the eigenvalue guard at each speed (SpeedResult.stable is None when off).")
        .def_property_readonly("has_sweep", [](const io::Study& s) { return s.sweep.has_value(); })
        .def_property_readonly(
            "sweep_cases",
            [](const io::Study& s) -> std::optional<std::size_t> {
                if (!s.sweep) return std::nullopt;
                return case_count(s.sweep->definition);
            },
            "Number of cases of the config's sweep, or None.")
        .def_property_readonly("warnings", [](const io::Study& s) { return s.warnings; },
                               "Located warnings of the input (as the CLI prints them).")
        .def(
            "validate",
            [](const io::Study& s) { check_study(s, s.speeds, s.f_hz); },
            "Raises InputError listing every problem of the car, track, speeds and grid.")
        .def("to_config", &io::write_config, "The study as a JSON config (text) in its unit system.")
        .def("copy", [](const io::Study& s) { return io::Study(s); })
        .def("__copy__", [](const io::Study& s) { return io::Study(s); })
        .def("__deepcopy__", [](const io::Study& s, py::dict) { return io::Study(s); })
        .def("__repr__",
             [](const io::Study& s) {
                 return "<fr9dof.Study " + source_name(s) + " (" + std::string(to_string(s.unit_system)) +
                        ", " + std::to_string(s.speeds.size()) + " speeds, " +
                        std::to_string(s.f_hz.size()) + " frequencies)>";
             })
        .def(py::pickle(
            [](const io::Study& s) {
                // The config writes tables inline: the files they came from travel apart, so
                // that a pickled study's sweep outputs name them as the original's do.
                return py::make_tuple(io::write_config(s), s.source.string(), s.source_kind,
                                      s.alignment_table_file, s.crosslevel_table_file);
            },
            [](py::tuple t) {
                io::Study s = io::parse_config(t[0].cast<std::string>(), t[1].cast<std::string>());
                s.source = t[1].cast<std::string>();
                s.source_kind = t[2].cast<std::string>();
                if (t.size() >= 5) {
                    s.alignment_table_file = t[3].cast<std::string>();
                    s.crosslevel_table_file = t[4].cast<std::string>();
                }
                return s;
            }));

    m.def(
        "load",
        [](const std::string& path) {
            py::gil_scoped_release release;
            return io::load_study(path);
        },
        py::arg("path"),
        "Reads a JSON config (.json) or an FR9DOF deck (any other name) through the I/O "
        "library. Raises NoInputError (missing file) or InputError (every problem, located).");
    m.def(
        "loads",
        [](const std::string& text, const std::string& name, const std::string& kind) {
            if (kind != "json" && kind != "deck")
                throw py::value_error("kind \"" + kind + "\": expected \"json\" or \"deck\"");
            io::Study s = io::load_study_from_string(
                text, name, kind == "json" ? io::InputKind::json : io::InputKind::deck);
            s.source = name;
            return s;
        },
        py::arg("text"), py::arg("name") = "<string>", py::arg("kind") = "json",
        "Parses a config or deck from text; `name` is the file name used in messages.");

    // ------------------------------------------------------------------------ results
    py::class_<Response>(m, "Response",
                         "The response to one track input at one speed (SI; read-only NumPy views).")
        .def_property_readonly("input", [](const Response& r) {
            return std::string(io::input_name(r.input));
        })
        .def_property_readonly(
            "transfer", [](py::object self) { return table_view(self.cast<Response&>().r().transfer, self); },
            "(n, 15) complex128: transfer functions of the 15 quantities per unit input "
            "[SI unit per m of alignment or per rad of crosslevel], rows = f_hz.")
        .def_property_readonly(
            "psd", [](py::object self) { return table_view(self.cast<Response&>().r().psd, self); },
            "(n, 16) float64: PSDs of the 15 quantities and of the track input [SI unit^2/Hz].")
        .def_property_readonly(
            "rms",
            [](py::object self) {
                const auto& a = self.cast<Response&>().r().rms;
                return vector_view(a.data(), a.size(), self);
            },
            "(16,) float64: RMS over the band [SI unit] (columns fr9dof.quantities).")
        .def_property_readonly(
            "cutoff_share",
            [](py::object self) {
                const auto& a = self.cast<Response&>().r().cutoff_share;
                return vector_view(a.data(), a.size(), self);
            },
            "(16,) float64: share of each column's variance outside the band [-].")
        .def(
            "rms_in",
            [](const Response& r, py::object units) {
                py::array_t<double> k = rms_multipliers(r.input, unit_system_of(units), 1);
                auto out = py::array_t<double>(kSpectra);
                for (int c = 0; c < kSpectra; ++c) out.mutable_at(c) = r.r().rms[c] * k.at(c);
                return out;
            },
            py::arg("units"), "RMS in 'SI', 'US' or a Study's units (fr9dof run's rms values).")
        .def(
            "psd_in",
            [](const Response& r, py::object units) {
                py::array_t<double> k = rms_multipliers(r.input, unit_system_of(units), 2);
                const auto& t = r.r().psd;
                const py::ssize_t n = t.rows();
                py::array_t<double, py::array::f_style> out({n, py::ssize_t(kSpectra)});
                for (int c = 0; c < kSpectra; ++c)
                    for (py::ssize_t i = 0; i < n; ++i) out.mutable_at(i, c) = t(i, c) * k.at(c);
                return out;
            },
            py::arg("units"), "(n, 16) PSDs in a unit system (a new array).")
        .def(
            "transfer_in",
            [](const Response& r, py::object units) {
                const UnitSystem us = unit_system_of(units);
                const auto& t = r.r().transfer;
                const py::ssize_t n = t.rows();
                py::array_t<std::complex<double>, py::array::f_style> out({n, py::ssize_t(kQuantities)});
                for (int q = 0; q < kQuantities; ++q) {
                    const double k = si_factor(track_dimension(r.input), us) /
                                     si_factor(quantity_dimension(q), us);
                    for (py::ssize_t i = 0; i < n; ++i) out.mutable_at(i, q) = t(i, q) * k;
                }
                return out;
            },
            py::arg("units"), "(n, 15) transfer functions in a unit system (a new array).")
        .def(
            "units", [](const Response& r, py::object units) {
                std::vector<std::string> out;
                for (int c = 0; c < kSpectra; ++c)
                    out.push_back(unit_name(column_dimension(c, r.input), unit_system_of(units)));
                return out;
            },
            py::arg("units") = "SI", "Unit labels of the 16 RMS columns in a unit system.");

    py::class_<SpeedResult, std::shared_ptr<SpeedResult>>(
        m, "SpeedResult", "Everything computed at one speed; arrays are read-only views [SI].")
        .def_property_readonly("speed", [](const SpeedResult& r) { return r.speed; }, "Speed [m/s].")
        .def("speed_in", [](const SpeedResult& r, py::object units) {
                 return io::speed_in_units(r.speed, unit_system_of(units));
             }, py::arg("units"), "Speed in a unit system (12 significant digits, as the CLI).")
        .def_property_readonly(
            "f_hz", [](py::object self) {
                const auto& r = self.cast<SpeedResult&>();
                return vector_view(r.f_hz.data(), r.f_hz.size(), self);
            }, "(n,) float64: the grid [Hz].")
        .def_property_readonly("alignment", [](std::shared_ptr<SpeedResult> r) {
            return Response{r, TrackInput::alignment};
        }, "Response to alignment [per m].")
        .def_property_readonly("crosslevel", [](std::shared_ptr<SpeedResult> r) {
            return Response{r, TrackInput::crosslevel};
        }, "Response to crosslevel [per rad].")
        .def_property_readonly(
            "rcond", [](py::object self) {
                const auto& r = self.cast<SpeedResult&>();
                return vector_view(r.rcond.data(), r.rcond.size(), self);
            }, "(n,) reciprocal condition of the system matrix per frequency [-].")
        .def_property_readonly(
            "warnings",
            [](const SpeedResult& r) {
                std::vector<std::pair<std::string, std::string>> out;
                for (const auto& w : io::effective_warnings(r)) out.emplace_back(w.code, w.message);
                return out;
            },
            "List of (code, message): singular_frequency, ill_conditioned, band_cutoff, "
            "unstable_speed (as results.json).")
        .def_property_readonly(
            "stable",
            [](const SpeedResult& r) -> std::optional<bool> {
                if (!r.stability.checked) return std::nullopt;
                return r.stability.stable;
            },
            "True/False from the eigenvalue guard, None when the study's check is off.")
        .def_property_readonly("max_real_part", [](const SpeedResult& r) {
            return r.stability.max_real_part;
        }, "Largest Re(s) of the eigenvalues [1/s] (NaN when not checked).")
        .def_property_readonly("unstable_modes", [](const SpeedResult& r) {
            return r.stability.unstable_modes;
        })
        .def_property_readonly("mass", [](py::object self) {
            return fixed_view(self.cast<SpeedResult&>().model.mass, self);
        }, "(9, 9) M [kg, kg m, kg m^2].")
        .def_property_readonly("damping", [](py::object self) {
            return fixed_view(self.cast<SpeedResult&>().model.damping, self);
        }, "(9, 9) C(V) [N s/m, N s, N m s].")
        .def_property_readonly("stiffness", [](py::object self) {
            return fixed_view(self.cast<SpeedResult&>().model.stiffness, self);
        }, "(9, 9) K [N/m, N, N m].")
        .def("__repr__", [](const SpeedResult& r) {
            return "<fr9dof.SpeedResult " + shortest(r.speed) + " m/s, " +
                   std::to_string(r.f_hz.size()) + " frequencies>";
        });

    m.def(
        "analyse",
        [](const io::Study& s, std::optional<py::object> speeds, std::optional<py::object> grid,
           std::optional<std::string> formulation, unsigned threads) {
            const std::vector<double> v = speeds_si_of(s, speeds);
            const std::vector<double> f = grid_of(s, grid);
            const AnalysisOptions options = analysis_options(s, formulation);
            check_study(s, v, f);
            std::vector<std::shared_ptr<SpeedResult>> out(v.size());
            for (auto& r : out) r = std::make_shared<SpeedResult>();
            // Copies (small structs): another Python thread may change the study meanwhile.
            const VehicleParams car = s.vehicle;
            const TrackSpectra& track = s.track;  // eqs. 15-16 or the tables
            {
                py::gil_scoped_release release;
                parallel_for(v.size(), threads, [&](std::size_t i) {
                    analyse_speed(car, track, v[i], f, options, *out[i]);  // in place, no copy
                });
            }
            return out;
        },
        py::arg("study"), py::arg("speeds") = py::none(), py::arg("grid") = py::none(),
        py::kw_only(), py::arg("formulation") = py::none(), py::arg("threads") = 1,
        "The forced response at each speed (study units; default the study's speeds) on a "
        "grid [Hz] (default the study's), as fr9dof run computes it: a list of SpeedResult. "
        "threads: speeds computed in parallel (0 = all cores); the GIL is released.");
    m.def(
        "results_json",
        [](const io::Study& s, const std::vector<std::shared_ptr<SpeedResult>>& results) {
            std::vector<SpeedResult> copy;  // the renderer takes values (small next to the JSON)
            for (const auto& r : results) copy.push_back(*r);
            py::gil_scoped_release release;
            return io::results_json(s, copy);
        },
        py::arg("study"), py::arg("results"), "results.json of fr9dof run for these results (text).");

    // -------------------------------------------------------------------------- modes
    py::class_<Mode>(m, "Mode", "One mode at one speed (docs/stability.md).")
        .def_readonly("eigenvalue", &Mode::eigenvalue, "s [1/s], Im s >= 0")
        .def_readonly("natural_frequency_hz", &Mode::natural_frequency_hz)
        .def_readonly("damped_frequency_hz", &Mode::damped_frequency_hz)
        .def_readonly("damping_ratio", &Mode::damping_ratio, "[-], < 0 grows")
        .def_readonly("oscillatory", &Mode::oscillatory)
        .def_readonly("stable", &Mode::stable)
        .def_readonly("kinematic", &Mode::kinematic)
        .def_readonly("length_scale", &Mode::length_scale, "L dividing the lateral DOFs [m]")
        .def_readonly("description", &Mode::description)
        .def_property_readonly("shape", [](const Mode& md) {
            std::vector<std::complex<double>> v(md.shape.begin(), md.shape.end());
            return owned_array(std::move(v), {kDofs});
        }, "(9,) complex: scaled shape (lateral DOFs / length_scale), largest component 1.")
        .def_property_readonly("energy", [](const Mode& md) {
            py::dict d;
            d["front_truck"] = md.energy.front_truck;
            d["rear_truck"] = md.energy.rear_truck;
            d["car_body"] = md.energy.car_body;
            return d;
        }, "Modal kinetic energy shares [-].")
        .def("__repr__", [](const Mode& md) {
            return "<fr9dof.Mode " + md.description + ": " + shortest(md.damped_frequency_hz) +
                   " Hz, damping ratio " + shortest(md.damping_ratio) + ">";
        });
    py::class_<io::ModesAtSpeed>(m, "Modes", "The modes of the car at one speed.")
        .def_readonly("speed", &io::ModesAtSpeed::speed, "[m/s]")
        .def_readonly("modes", &io::ModesAtSpeed::modes, "list of Mode, by natural frequency")
        .def_readonly("stable", &io::ModesAtSpeed::stable)
        .def_readonly("max_real_part", &io::ModesAtSpeed::max_real_part, "[1/s]")
        .def_readonly("truck_kinematic_hz", &io::ModesAtSpeed::truck_kinematic_hz)
        .def_readonly("wheelset_kinematic_hz", &io::ModesAtSpeed::wheelset_kinematic_hz)
        .def_property_readonly("eigenvalues", [](const io::ModesAtSpeed& s) {
            std::vector<std::complex<double>> v;
            for (const auto& md : s.modes) v.push_back(md.eigenvalue);
            return owned_array(std::move(v), {py::ssize_t(s.modes.size())});
        }, "(modes,) complex eigenvalues [1/s] (Im >= 0)");
    m.def(
        "modes",
        [](const io::Study& s, double speed, std::optional<std::string> formulation) {
            const double v = to_si(speed, Dimension::speed, s.unit_system);
            check_study(s, {v}, s.f_hz);
            const ModelOptions options = analysis_options(s, formulation).model;
            const io::Study copy = s;  // another Python thread may change `s` meanwhile
            py::gil_scoped_release release;
            return io::modes_at_speed(copy, options, v);
        },
        py::arg("study"), py::arg("speed"), py::kw_only(), py::arg("formulation") = py::none(),
        "Eigenvalues and modes at a speed [study units] (fr9dof modes).");
    m.def(
        "modes_json",
        [](const io::Study& s, const std::vector<io::ModesAtSpeed>& at,
           std::optional<std::string> formulation) {
            return io::modes_json(s, analysis_options(s, formulation).model, at);
        },
        py::arg("study"), py::arg("modes"), py::kw_only(), py::arg("formulation") = py::none(),
        "The document of `fr9dof modes --json` for a list of Modes.");

    py::class_<CriticalSpeedResult>(m, "CriticalSpeed", "Result of a critical speed search [SI].")
        .def_property_readonly("status", [](const CriticalSpeedResult& r) {
            return std::string(to_string(r.status));
        }, "'found', 'none_in_range' or 'unstable_at_start'")
        .def_readonly("critical_speed", &CriticalSpeedResult::critical_speed, "[m/s] or None")
        .def_readonly("bracket_low", &CriticalSpeedResult::bracket_low, "[m/s]")
        .def_readonly("bracket_high", &CriticalSpeedResult::bracket_high, "[m/s]")
        .def_readonly("tolerance", &CriticalSpeedResult::tolerance, "[m/s]")
        .def_readonly("mode", &CriticalSpeedResult::mode, "the Mode that goes unstable, or None")
        .def_readonly("evaluations", &CriticalSpeedResult::evaluations)
        .def_readonly("min_tracking_mac", &CriticalSpeedResult::min_tracking_mac)
        .def_property_readonly("speeds", [](const CriticalSpeedResult& r) {
            return std::vector<double>(r.speeds);
        }, "speeds of the tracked loci [m/s]")
        .def_property_readonly("loci", [](const CriticalSpeedResult& r) {
            py::list out;
            for (const auto& l : r.loci) {
                py::dict d;
                d["description"] = l.description;
                d["natural_frequency_hz"] = py::array(py::cast(l.natural_frequency_hz));
                d["damped_frequency_hz"] = py::array(py::cast(l.damped_frequency_hz));
                d["damping_ratio"] = py::array(py::cast(l.damping_ratio));
                d["eigenvalue"] = py::array(py::cast(l.eigenvalue));
                out.append(d);
            }
            return out;
        }, "tracked modes: dicts of arrays per speed");
    m.def(
        "critical_speed",
        [](const io::Study& s, double v_from, double v_to, double tolerance, int steps,
           std::optional<std::string> formulation) {
            const UnitSystem us = s.unit_system;
            check_study(s, s.speeds.empty() ? std::vector<double>{1.0} : s.speeds, s.f_hz);
            CriticalSpeedOptions options;
            options.model = analysis_options(s, formulation).model;
            options.tolerance_m_per_s = to_si(tolerance, Dimension::speed, us);
            options.coarse_steps = steps;
            const VehicleParams car = s.vehicle;
            py::gil_scoped_release release;
            return critical_speed(car, to_si(v_from, Dimension::speed, us),
                                  to_si(v_to, Dimension::speed, us), options);
        },
        py::arg("study"), py::arg("v_from"), py::arg("v_to"), py::arg("tolerance") = 0.01,
        py::arg("steps") = 100, py::kw_only(), py::arg("formulation") = py::none(),
        "The lowest speed in [v_from, v_to] (study units; tolerance too) where a mode goes "
        "unstable (fr9dof critical-speed).");
    m.def(
        "critical_speed_json",
        [](const io::Study& s, const CriticalSpeedResult& r, double v_from, double v_to,
           double tolerance, int steps, bool loci, std::optional<std::string> formulation) {
            io::CriticalSpeedRequest req;
            req.from = v_from;
            req.to = v_to;
            req.tolerance = tolerance;
            req.steps = steps;
            req.loci = loci;
            return io::critical_speed_json(s, analysis_options(s, formulation).model, r, req);
        },
        py::arg("study"), py::arg("result"), py::arg("v_from"), py::arg("v_to"),
        py::arg("tolerance") = 0.01, py::arg("steps") = 100, py::arg("loci") = false, py::kw_only(),
        py::arg("formulation") = py::none(), "The document of `fr9dof critical-speed --json`.");

    // -------------------------------------------------------------------------- sweeps
    py::class_<SweepResult, std::shared_ptr<SweepResult>>(
        m, "SweepResult",
        "The cases of a sweep's shard in increasing case index; arrays (cases, ...) [SI].")
        .def_property_readonly("cases_total", [](const SweepResult& r) { return r.summary.cases_total; })
        .def_property_readonly("cases_run", [](const SweepResult& r) { return r.summary.cases_run; })
        .def_property_readonly("unstable", [](const SweepResult& r) { return r.summary.unstable; })
        .def_property_readonly("failed", [](const SweepResult& r) { return r.summary.failed; })
        .def_property_readonly("threads", [](const SweepResult& r) { return r.summary.threads; })
        .def_property_readonly("shard", [](const SweepResult& r) {
            return py::make_tuple(r.shard_index, r.shard_count);
        }, "(index, count), 0-based index")
        .def_property_readonly("axis_names", [](const SweepResult& r) {
            std::vector<std::string> v;
            for (const auto& a : r.definition.axes) v.push_back(a.name);
            return v;
        })
        .def_property_readonly("errors", [](const SweepResult& r) { return r.errors; },
                               "per case: '' or why it failed")
        .def_property_readonly("warnings", [](const SweepResult& r) { return r.warnings; },
                               "per case: list of (code, message)")
        .def("__getattr__", [](const SweepResult& r, const std::string& name) -> py::object {
            if (r.arrays.contains(name)) return r.arrays[py::str(name)];
            throw py::attribute_error("SweepResult has no attribute " + name);
        })
        .def_property_readonly("arrays", [](const SweepResult& r) { return r.arrays; },
                               "the arrays by name (index, speed, axis_values, stable, checked, "
                               "max_real_part, alignment_rms, crosslevel_rms, "
                               "alignment_cutoff_share, crosslevel_cutoff_share)")
        .def_property_readonly("csv_header", [](const SweepResult& r) {
            return io::sweep_csv_header(r.study, r.definition);
        }, "summary.csv's header line (fr9dof sweep)")
        .def_property_readonly("csv_rows", [](const SweepResult& r) -> py::object {
            if (!r.rows_kept) return py::none();
            return py::cast(r.rows);
        }, "summary.csv rows of the cases (with csv_rows=True), each ending with a newline")
        .def("description_json", [](const SweepResult& r) {
            return io::sweep_description_json(r.study, r.definition, r.summary, r.shard_index,
                                              r.shard_count);
        }, "sweep.json of this shard");

    m.def(
        "sweep",
        [](const io::Study& s, std::optional<py::tuple> shard, unsigned threads, bool csv_rows,
           bool jsonl) {
            if (!s.sweep)
                input_error(source_name(s) + ": /sweep",
                            "no \"sweep\" object in the config (see docs/batch.md)");
            check_study(s, s.sweep->definition.speeds, s.f_hz);
            SweepOptions options;
            options.threads = threads;
            options.analysis = s.analysis;
            options.ride = s.ride;  // the config's "ride" object: ride values per case
            if (shard) {
                if (shard->size() != 2) throw py::value_error("shard: expected (index, count)");
                const auto k = (*shard)[0].cast<long long>(), n = (*shard)[1].cast<long long>();
                if (n < 1 || k < 0 || k >= n)
                    throw io::IoError(io::usage, "shard",
                                      "(" + std::to_string(k) + ", " + std::to_string(n) +
                                          "): expected 0 <= index < count");
                options.shard_index = std::size_t(k);
                options.shard_count = std::size_t(n);
            }
            auto out = std::make_shared<SweepResult>();
            out->study = s;
            out->definition = s.sweep->definition;
            out->shard_index = options.shard_index;
            out->shard_count = options.shard_count;
            out->rows_kept = csv_rows || jsonl;
            const std::size_t naxes = out->definition.axes.size();
            std::vector<std::uint64_t> index;
            std::vector<double> speed, axis_values, max_re, rms_a, rms_c, cut_a, cut_c;
            std::vector<std::uint8_t> stable, checked;
            // Ride (with a "ride" object): (cases, points, 3 inputs), NaN / false for a
            // failed case.
            std::size_t npoints = 0;
            std::vector<std::string> point_names;
            if (out->study.ride) {
                for (const BodyPoint& p : out->study.ride->body_points.empty()
                                              ? default_body_points(out->study.vehicle)
                                              : out->study.ride->body_points)
                    point_names.push_back(p.name);
                npoints = point_names.size();
            }
            std::vector<double> ride_acc, ride_wz, ride_aw;
            std::vector<std::uint8_t> ride_wz_complete, ride_aw_complete;
            {
                py::gil_scoped_release release;
                out->summary = run_sweep(  // on the copy: `s` may change meanwhile
                    out->study.vehicle, out->study.track, out->study.f_hz,
                    out->definition, options,
                    [&](const SweepCaseResult& r) {
                        index.push_back(r.index);
                        speed.push_back(r.speed);
                        axis_values.insert(axis_values.end(), r.axis_values.begin(), r.axis_values.end());
                        max_re.push_back(r.stability.max_real_part);
                        stable.push_back(r.stability.stable);
                        checked.push_back(r.stability.checked);
                        rms_a.insert(rms_a.end(), r.alignment_rms.begin(), r.alignment_rms.end());
                        rms_c.insert(rms_c.end(), r.crosslevel_rms.begin(), r.crosslevel_rms.end());
                        cut_a.insert(cut_a.end(), r.alignment_cutoff_share.begin(),
                                     r.alignment_cutoff_share.end());
                        cut_c.insert(cut_c.end(), r.crosslevel_cutoff_share.begin(),
                                     r.crosslevel_cutoff_share.end());
                        for (std::size_t p = 0; p < npoints; ++p)
                            for (int i = 0; i < kExtendedInputs; ++i) {
                                const bool has = p < r.ride.size();
                                const double nan = std::numeric_limits<double>::quiet_NaN();
                                ride_acc.push_back(has ? r.ride[p].acceleration_rms[i] : nan);
                                ride_wz.push_back(has ? r.ride[p].sperling_wz[i].value : nan);
                                ride_aw.push_back(has ? r.ride[p].iso2631_wd_rms[i].value : nan);
                                ride_wz_complete.push_back(has && r.ride[p].sperling_wz[i].band_complete);
                                ride_aw_complete.push_back(has && r.ride[p].iso2631_wd_rms[i].band_complete);
                            }
                        out->errors.push_back(r.error);
                        std::vector<std::pair<std::string, std::string>> w;
                        for (const auto& x : r.warnings) w.emplace_back(x.code, x.message);
                        out->warnings.push_back(std::move(w));
                        if (jsonl)
                            out->rows.push_back(io::sweep_case_line(out->study, out->definition, r));
                        else if (csv_rows)
                            out->rows.push_back(io::sweep_csv_row(out->study, out->definition, r));
                    });
            }
            const auto n = py::ssize_t(index.size());
            py::dict& a = out->arrays;
            a["index"] = owned_array(std::move(index), {n});
            a["speed"] = owned_array(std::move(speed), {n});
            a["axis_values"] = owned_array(std::move(axis_values), {n, py::ssize_t(naxes)});
            a["max_real_part"] = owned_array(std::move(max_re), {n});
            a["stable"] = owned_array(std::move(stable), {n}).attr("astype")("bool");
            a["checked"] = owned_array(std::move(checked), {n}).attr("astype")("bool");
            a["alignment_rms"] = owned_array(std::move(rms_a), {n, kSpectra});
            a["crosslevel_rms"] = owned_array(std::move(rms_c), {n, kSpectra});
            a["alignment_cutoff_share"] = owned_array(std::move(cut_a), {n, kSpectra});
            a["crosslevel_cutoff_share"] = owned_array(std::move(cut_c), {n, kSpectra});
            if (out->study.ride) {
                const std::vector<py::ssize_t> shape{n, py::ssize_t(npoints), kExtendedInputs};
                a["ride_points"] = py::cast(point_names);
                a["ride_acceleration_rms"] = owned_array(std::move(ride_acc), shape);
                a["ride_sperling_wz"] = owned_array(std::move(ride_wz), shape);
                a["ride_iso2631_wd_rms"] = owned_array(std::move(ride_aw), shape);
                a["ride_sperling_band_complete"] =
                    owned_array(std::move(ride_wz_complete), shape).attr("astype")("bool");
                a["ride_iso2631_band_complete"] =
                    owned_array(std::move(ride_aw_complete), shape).attr("astype")("bool");
            }
            return out;
        },
        py::arg("study"), py::arg("shard") = py::none(), py::kw_only(), py::arg("threads") = 0,
        py::arg("csv_rows") = false, py::arg("jsonl") = false,
        "Runs the study's sweep (its config's \"sweep\"), or the shard (index, count) of it "
        "(cases with case % count == index; the CLI's --shard K/N is (K-1, N)), on `threads` "
        "threads (0 = all cores), GIL released. csv_rows=True keeps each case's summary.csv "
        "row (jsonl=True: its cases.jsonl line instead), rendered by the I/O library as "
        "fr9dof sweep writes them. Arrays: index (cases,) uint64, speed (cases,) [m/s], "
        "axis_values (cases, axes) [factor or SI], stable/checked (cases,) bool, "
        "max_real_part (cases,) [1/s], alignment_rms/crosslevel_rms and *_cutoff_share "
        "(cases, 16) [SI]. With a \"ride\" object in the config also ride_points (names), "
        "ride_acceleration_rms [m/s^2], ride_sperling_wz [-], ride_iso2631_wd_rms [m/s^2] "
        "(cases, points, 3: alignment, crosslevel, combined; NaN for a failed case) and "
        "ride_sperling_band_complete / ride_iso2631_band_complete (same shape, bool).");
}
