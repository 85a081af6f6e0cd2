// Unit systems and the 16 result columns: labels and SI factors of the RMS, PSD and transfer
// columns (fr9dof/units.hpp, fr9dof/response.hpp; docs/python.md "Units", "Columns").
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "bindings.hpp"

namespace fr9dof::python {

std::string shortest(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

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

namespace {

std::vector<std::string> column_names() {
    std::vector<std::string> out;
    for (const auto& n : quantity_names()) out.emplace_back(n);
    out.emplace_back("track_input");
    return out;
}

}  // namespace

TrackInput parse_input(const std::string& s) {
    if (s == "alignment") return TrackInput::alignment;
    if (s == "crosslevel") return TrackInput::crosslevel;
    throw py::value_error("input \"" + s + "\": expected \"alignment\" or \"crosslevel\"");
}

py::array rms_multipliers(TrackInput input, UnitSystem us, int power) {
    std::vector<double> k(kSpectra);
    for (int c = 0; c < kSpectra; ++c)
        k[c] = std::pow(1.0 / si_factor(column_dimension(c, input), us), power);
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
}

}  // namespace fr9dof::python
