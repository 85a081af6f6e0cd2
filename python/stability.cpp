// Modes and the critical speed (fr9dof/stability.hpp): fr9dof.modes, fr9dof.critical_speed and
// the documents of `fr9dof modes --json` and `fr9dof critical-speed --json`
// (fr9dof/io/stability_output.hpp).
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"

namespace fr9dof::python {

void bind_stability(py::module_& m) {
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
}

}  // namespace fr9dof::python
