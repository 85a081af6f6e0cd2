// Unit systems and the 16 result columns: labels and SI factors of the RMS, PSD and transfer
// columns, from the I/O library's one table (fr9dof/io/units.hpp; docs/python.md "Units",
// "Columns"), so that an array in US units is the very numbers results.json writes.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "bindings.hpp"

namespace fr9dof::python {

UnitSystem parse_unit_system(const std::string& s) {
    // Exactly as a config's "unit_system" and the CLI take them: "us" is refused, not guessed.
    if (s == "SI") return UnitSystem::SI;
    if (s == "US") return UnitSystem::US;
    std::string upper = s;
    std::transform(upper.begin(), upper.end(), upper.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    const std::string hint =
        (upper == "SI" || upper == "US") ? " (did you mean \"" + upper + "\"?)" : std::string();
    throw py::value_error("unit system \"" + s + "\": expected \"SI\" or \"US\"" + hint);
}

UnitSystem unit_system_of(py::handle h) {
    if (py::isinstance<io::Study>(h)) return h.cast<const io::Study&>().unit_system;
    if (py::isinstance<py::str>(h)) return parse_unit_system(h.cast<std::string>());
    throw py::type_error("units: expected \"SI\", \"US\" or a Study, got " + describe(h));
}

std::string describe(py::handle h) {
    std::string type = py::str(py::type::handle_of(h).attr("__name__"));
    if (py::isinstance<py::str>(h) || py::isinstance<py::bool_>(h) || py::isinstance<py::int_>(h) ||
        py::isinstance<py::float_>(h)) {
        std::string r = py::repr(h);
        if (r.size() > 40) r = r.substr(0, 37) + "...";
        return type + " " + r;
    }
    return type;
}

double number_arg(py::handle h, const std::string& name, const std::string& unit) {
    const std::string expected = unit.empty() ? "a number" : "a number [" + unit + "]";
    // bool is an int in Python, a str may hold digits: both are refused, as a config refuses
    // true and "40" where a number belongs.
    if (!py::isinstance<py::bool_>(h) && !py::isinstance<py::str>(h) &&
        PyNumber_Check(h.ptr()) && !PyComplex_Check(h.ptr())) {
        auto np = py::module_::import("numpy");
        if (!py::isinstance(h, np.attr("bool_")) && !py::isinstance(h, np.attr("complexfloating")) &&
            !py::isinstance(h, np.attr("ndarray"))) {
            const double v = PyFloat_AsDouble(h.ptr());  // __float__ (int, NumPy scalars)
            if (!(v == -1.0 && PyErr_Occurred())) return v;
            PyErr_Clear();
        }
    }
    throw py::type_error(name + ": expected " + expected + ", got " + describe(h));
}

std::vector<double> array_to_vector(py::handle h, const std::string& name,
                                    const std::string& unit) {
    const std::string expected =
        "a number or a sequence of numbers" + (unit.empty() ? std::string() : " [" + unit + "]");
    if (h.is_none() || py::isinstance<py::str>(h) || py::isinstance<py::bytes>(h) ||
        py::isinstance<py::dict>(h))
        throw py::type_error(name + ": expected " + expected + ", got " + describe(h));
    auto np = py::module_::import("numpy");
    if (py::isinstance(h, np.attr("ndarray"))) {
        const std::string kind = py::str(h.attr("dtype").attr("kind"));
        if (kind != "i" && kind != "u" && kind != "f")
            throw py::type_error(name + ": expected " + expected + ", got an array of dtype " +
                                 std::string(py::str(h.attr("dtype"))));
    } else if (py::isinstance<py::sequence>(h) || py::hasattr(h, "__iter__")) {
        py::list items;
        for (py::handle x : py::iter(h)) items.append(x);
        std::vector<double> out;
        out.reserve(items.size());
        for (std::size_t i = 0; i < items.size(); ++i) {
            py::handle x = items[i];
            if (py::isinstance<py::sequence>(x) && !py::isinstance<py::str>(x))
                throw py::value_error(name + ": expected a one-dimensional sequence of numbers, " +
                                      name + "[" + std::to_string(i) + "] is a " + describe(x));
            out.push_back(number_arg(x, name + "[" + std::to_string(i) + "]", unit));
        }
        return out;
    } else {
        return {number_arg(h, name, unit)};
    }
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
    if (!a) throw py::type_error(name + ": expected " + expected + ", got " + describe(h));
    if (a.ndim() > 1)
        throw py::value_error(name + ": expected a one-dimensional sequence of numbers, got an "
                              "array of shape " + std::string(py::str(h.attr("shape"))));
    if (a.ndim() == 0) return {a.data()[0]};
    return std::vector<double>(a.data(), a.data() + a.size());
}

namespace {

std::vector<std::string> column_names() {
    std::vector<std::string> out;
    for (const auto& n : quantity_names()) out.emplace_back(n);
    out.emplace_back("track_input");
    return out;
}

FR9DOF_PY_ARG(InputTag, "input", "\"alignment\" or \"crosslevel\" (str)");

}  // namespace

TrackInput parse_input(const std::string& s) {
    if (s == "alignment") return TrackInput::alignment;
    if (s == "crosslevel") return TrackInput::crosslevel;
    throw py::value_error("input \"" + s + "\": expected \"alignment\" or \"crosslevel\"");
}

py::array rms_multipliers(TrackInput input, UnitSystem us) {
    std::vector<double> k(kSpectra);
    for (int c = 0; c < kSpectra; ++c) k[c] = io::rms_from_si_multiplier(c, input, us);
    return owned_array(std::move(k), {kSpectra});
}

py::array psd_multipliers(TrackInput input, UnitSystem us) {
    std::vector<double> k(kSpectra);
    for (int c = 0; c < kSpectra; ++c) k[c] = io::spectrum_from_si_multiplier(c, input, us);
    return owned_array(std::move(k), {kSpectra});
}

void bind_units(py::module_& m) {
    m.attr("quantities") = column_names();
    m.attr("dofs") = [] {
        std::vector<std::string> v;
        for (const auto& n : dof_names()) v.emplace_back(n);
        return v;
    }();

    // ----------------------------------------------------------------------------- units
    m.def(
        "rms_units",
        [](const Arg<std::string, InputTag>& input, py::object units) {
            std::vector<std::string> out;
            const TrackInput in = parse_input(*input);
            for (int c = 0; c < kSpectra; ++c)
                out.push_back(io::spectrum_column_unit(c, in, unit_system_of(units)));
            return out;
        },
        py::arg("input"), py::arg("units") = "SI",
        "Unit labels of the 16 RMS columns (fr9dof.quantities) of an input ('alignment' or "
        "'crosslevel') in a unit system ('SI', 'US' or a Study). PSDs are in unit^2/Hz, "
        "transfer functions in unit per unit of the track input (the last label).");
    m.def(
        "from_si_factors",
        [](const Arg<std::string, InputTag>& input, py::object units) {
            return rms_multipliers(parse_input(*input), unit_system_of(units));
        },
        py::arg("input"), py::arg("units"),
        "(16,) multipliers from SI to a unit system for the RMS columns of an input: "
        "value_in_units = value_si * factor (PSDs: factor**2).");
}

}  // namespace fr9dof::python
