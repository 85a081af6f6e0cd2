// The parameters of a car and a track by JSON pointer (fr9dof/io/config.hpp's leaves), the
// manual's sample car and track, FR9DOF's grid (fr9dof/frequency_grid.hpp).
#include <string>

#include "bindings.hpp"

namespace fr9dof::python {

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

namespace {
FR9DOF_PY_ARG(PointsPerDecadeTag, "points_per_decade", "an int (points per decade of frequency)");
}  // namespace

void bind_parameters(py::module_& m) {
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
        [](py::object fstart, const Arg<int, PointsPerDecadeTag>& ppd, py::object fstop) {
            return fr9dof_grid(number_arg(fstart, "fstart_hz", "Hz"), *ppd,
                               number_arg(fstop, "fstop_hz", "Hz"));
        },
        py::arg("fstart_hz") = 0.1, py::arg("points_per_decade") = 40, py::arg("fstop_hz") = 20.0,
        "FR9DOF's frequency grid [Hz] (list).");
}

}  // namespace fr9dof::python
