// Modes and the critical speed (fr9dof/stability.hpp): fr9dof.modes, fr9dof.critical_speed and
// the documents of `fr9dof modes --json` and `fr9dof critical-speed --json`
// (fr9dof/io/stability_output.hpp).
#include <complex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bindings.hpp"

namespace fr9dof::python {

namespace {

/// A mode and the unit system of its length scale (the study's).
struct PyMode {
    Mode m;
    UnitSystem us = UnitSystem::SI;
};
/// The modes at one speed, in the study's unit system.
struct PyModes {
    io::ModesAtSpeed m;
    UnitSystem us = UnitSystem::SI;
};
/// A critical-speed search, in the study's unit system, with the request it answers.
struct PyCritical {
    CriticalSpeedResult r;
    UnitSystem us = UnitSystem::SI;
    io::CriticalSpeedRequest request;
};

double speed_out(double v, UnitSystem us) { return io::speed_in_units(v, us); }
std::string speed_unit(UnitSystem us) { return std::string(unit_label(Dimension::speed, us)); }

FR9DOF_PY_ARG(ModesListTag, "modes", "a list of fr9dof.Modes (fr9dof.modes)");
FR9DOF_PY_ARG(CriticalResultTag, "result", "a fr9dof.CriticalSpeed (fr9dof.critical_speed)");
FR9DOF_PY_ARG(StepsTag, "steps", "an int (the coarse scan's speeds)");
FR9DOF_PY_ARG(LociTag, "loci", "True or False");

}  // namespace

void bind_stability(py::module_& m) {
    py::class_<PyMode>(m, "Mode", "One mode at one speed (docs/stability.md).")
        .def_property_readonly("eigenvalue", [](const PyMode& p) { return p.m.eigenvalue; },
                               "s [1/s], Im s >= 0")
        .def_property_readonly("natural_frequency_hz", [](const PyMode& p) { return p.m.natural_frequency_hz; },
                               "[Hz]")
        .def_property_readonly("damped_frequency_hz", [](const PyMode& p) { return p.m.damped_frequency_hz; },
                               "[Hz]")
        .def_property_readonly("damping_ratio", [](const PyMode& p) { return p.m.damping_ratio; },
                               "[-], < 0 grows")
        .def_property_readonly("oscillatory", [](const PyMode& p) { return p.m.oscillatory; })
        .def_property_readonly("stable", [](const PyMode& p) { return p.m.stable; })
        .def_property_readonly("kinematic", [](const PyMode& p) { return p.m.kinematic; })
        .def_property_readonly("length_scale", [](const PyMode& p) {
            return from_si(p.m.length_scale, Dimension::length, p.us);
        }, "L dividing the lateral DOFs [ft or m: the study's units]")
        .def_property_readonly("description", [](const PyMode& p) { return p.m.description; })
        .def_property_readonly("shape", [](const PyMode& p) {
            std::vector<std::complex<double>> v(p.m.shape.begin(), p.m.shape.end());
            return owned_array(std::move(v), {kDofs});
        }, "(9,) complex: scaled shape (lateral DOFs / length_scale), largest component 1 [-].")
        .def_property_readonly("energy", [](const PyMode& p) {
            py::dict d;
            d["front_truck"] = p.m.energy.front_truck;
            d["rear_truck"] = p.m.energy.rear_truck;
            d["car_body"] = p.m.energy.car_body;
            return d;
        }, "Modal kinetic energy shares [-].")
        .def("__repr__", [](const PyMode& p) {
            return "<fr9dof.Mode " + p.m.description + ": " + io::format_number(p.m.damped_frequency_hz) +
                   " Hz, damping ratio " + io::format_number(p.m.damping_ratio) + ">";
        });
    py::class_<PyModes>(m, "Modes", "The modes of the car at one speed (the study's units).")
        .def_property_readonly("unit_system", [](const PyModes& p) { return std::string(to_string(p.us)); })
        .def_property_readonly("speed", [](const PyModes& p) { return speed_out(p.m.speed, p.us); },
                               "[ft/s or m/s: the study's units]")
        .def_property_readonly("modes", [](const PyModes& p) {
            std::vector<PyMode> v;
            for (const auto& md : p.m.modes) v.push_back(PyMode{md, p.us});
            return v;
        }, "list of Mode, by natural frequency")
        .def_property_readonly("stable", [](const PyModes& p) { return p.m.stable; })
        .def_property_readonly("max_real_part", [](const PyModes& p) { return p.m.max_real_part; }, "[1/s]")
        .def_property_readonly("truck_kinematic_hz", [](const PyModes& p) { return p.m.truck_kinematic_hz; },
                               "[Hz]")
        .def_property_readonly("wheelset_kinematic_hz",
                               [](const PyModes& p) { return p.m.wheelset_kinematic_hz; }, "[Hz]")
        .def_property_readonly("eigenvalues", [](const PyModes& p) {
            std::vector<std::complex<double>> v;
            for (const auto& md : p.m.modes) v.push_back(md.eigenvalue);
            return owned_array(std::move(v), {py::ssize_t(p.m.modes.size())});
        }, "(modes,) complex eigenvalues [1/s] (Im >= 0)")
        .def("__repr__", [](const PyModes& p) {
            return "<fr9dof.Modes at " + io::format_number(speed_out(p.m.speed, p.us)) + " " + speed_unit(p.us) +
                   ": " + std::to_string(p.m.modes.size()) + " modes, " +
                   (p.m.stable ? "stable" : "UNSTABLE") + ">";
        });
    m.def(
        "modes",
        [](StudyArg study, py::object speed, const FormulationArg& formulation) {
            const io::Study& s = study;
            const double v =
                to_si(number_arg(speed, "speed", speed_unit(s.unit_system)), Dimension::speed, s.unit_system);
            check_study(s, {v}, s.f_hz, "speed");
            const ModelOptions options = analysis_options(s, formulation).model;
            const io::Study copy = s;  // another Python thread may change `s` meanwhile
            PyModes out{{}, s.unit_system};
            {
                py::gil_scoped_release release;
                out.m = io::modes_at_speed(copy, options, v);
            }
            return out;
        },
        py::arg("study"), py::arg("speed"), py::kw_only(), py::arg("formulation") = py::none(),
        "Eigenvalues and modes at a speed [study units] (fr9dof modes).");
    m.def(
        "modes_json",
        [](StudyArg study, const Arg<std::vector<PyModes>, ModesListTag>& at,
           const FormulationArg& formulation) {
            const io::Study& s = study;
            std::vector<io::ModesAtSpeed> v;
            for (const auto& p : *at) v.push_back(p.m);
            return io::modes_json(s, analysis_options(s, formulation).model, v);
        },
        py::arg("study"), py::arg("modes"), py::kw_only(), py::arg("formulation") = py::none(),
        "The document of `fr9dof modes --json` for a list of Modes.");

    py::class_<PyCritical>(m, "CriticalSpeed",
                           "Result of a critical speed search, in the study's units (unit_system).")
        .def_property_readonly("unit_system", [](const PyCritical& p) { return std::string(to_string(p.us)); })
        .def_property_readonly("status", [](const PyCritical& p) {
            return std::string(to_string(p.r.status));
        }, "'found', 'none_in_range' or 'unstable_at_start'")
        .def_property_readonly("critical_speed", [](const PyCritical& p) -> std::optional<double> {
            if (!p.r.critical_speed) return std::nullopt;
            return speed_out(*p.r.critical_speed, p.us);
        }, "[ft/s or m/s: the study's units] or None")
        .def_property_readonly("critical_speed_m_per_s",
                               [](const PyCritical& p) { return p.r.critical_speed; }, "[m/s] or None")
        .def_property_readonly("bracket_low", [](const PyCritical& p) { return speed_out(p.r.bracket_low, p.us); },
                               "[study units]")
        .def_property_readonly("bracket_high", [](const PyCritical& p) { return speed_out(p.r.bracket_high, p.us); },
                               "[study units]")
        .def_property_readonly("tolerance", [](const PyCritical& p) {
            return from_si(p.r.tolerance, Dimension::speed, p.us);
        }, "[study units]")
        .def_property_readonly("mode", [](const PyCritical& p) -> std::optional<PyMode> {
            if (!p.r.mode) return std::nullopt;
            return PyMode{*p.r.mode, p.us};
        }, "the Mode that goes unstable, or None")
        .def_property_readonly("evaluations", [](const PyCritical& p) { return p.r.evaluations; })
        .def_property_readonly("min_tracking_mac", [](const PyCritical& p) { return p.r.min_tracking_mac; })
        .def_property_readonly("speeds", [](const PyCritical& p) {
            std::vector<double> v;
            for (double x : p.r.speeds) v.push_back(speed_out(x, p.us));
            return owned_array(std::move(v), {py::ssize_t(p.r.speeds.size())});
        }, "speeds of the tracked loci [study units]")
        .def_property_readonly("loci", [](const PyCritical& p) {
            py::list out;
            for (const auto& l : p.r.loci) {
                py::dict d;
                d["description"] = l.description;
                d["natural_frequency_hz"] = py::array(py::cast(l.natural_frequency_hz));
                d["damped_frequency_hz"] = py::array(py::cast(l.damped_frequency_hz));
                d["damping_ratio"] = py::array(py::cast(l.damping_ratio));
                d["eigenvalue"] = py::array(py::cast(l.eigenvalue));
                out.append(d);
            }
            return out;
        }, "tracked modes: dicts of arrays per speed ([Hz], [-], [1/s])")
        .def("__repr__", [](const PyCritical& p) {
            std::string out = "<fr9dof.CriticalSpeed " + std::string(to_string(p.r.status));
            if (p.r.critical_speed)
                out += " " + io::format_number(speed_out(*p.r.critical_speed, p.us)) + " " + speed_unit(p.us);
            if (p.r.mode) out += " (" + p.r.mode->description + ")";
            return out + ">";
        });
    m.def(
        "critical_speed",
        [](StudyArg study, py::object v_from, py::object v_to, py::object tolerance,
           py::object steps, const FormulationArg& formulation) {
            const io::Study& s = study;
            const UnitSystem us = s.unit_system;
            const std::string unit = speed_unit(us);
            io::CriticalSpeedRequest req;
            req.from = number_arg(v_from, "v_from", unit);
            req.to = number_arg(v_to, "v_to", unit);
            req.tolerance = number_arg(tolerance, "tolerance", unit);
            if (!py::isinstance<py::int_>(steps) || py::isinstance<py::bool_>(steps))
                throw py::type_error("steps: expected an int, got " + describe(steps));
            const long long n = steps.cast<long long>();
            req.steps = n < 1 ? 0 : n > 100000 ? 100001 : int(n);
            try {
                io::check_critical_speed_request(req, us);  // the CLI's rules (InputError, code 64)
            } catch (const io::IoError& e) {
                // The rules name the CLI's options; here they are this call's arguments.
                const auto argument = [](std::string text) {
                    for (const auto& [option, name] :
                         {std::pair<const char*, const char*>{"--from", "v_from"}, {"--tol", "tolerance"},
                          {"--to", "v_to"}, {"--steps", "steps"}})  // --tol before --to
                        for (auto at = text.find(option); at != std::string::npos; at = text.find(option))
                            text.replace(at, std::string_view(option).size(), name);
                    return text;
                };
                throw io::IoError(e.code(), "argument " + argument(e.where()), argument(e.message()));
            }
            check_study(s, s.speeds.empty() ? std::vector<double>{1.0} : s.speeds, s.f_hz);
            const ModelOptions model = analysis_options(s, formulation).model;
            const io::Study copy = s;  // another Python thread may change `s` meanwhile
            PyCritical out{{}, us, req};
            // Ctrl-C: the signal's handler runs after each scan speed (the GIL taken for
            // it); what it raises stops the search and is re-raised with the GIL back.
            struct Interrupted {};
            std::optional<py::error_already_set> pending;
            const auto progress = [&pending](double, double, double, int) {
                py::gil_scoped_acquire gil;
                if (PyErr_CheckSignals() != 0) {
                    pending.emplace();
                    throw Interrupted{};
                }
            };
            try {
                py::gil_scoped_release release;
                // The CLI's search (io/stability_output.hpp), the same request
                out.r = io::find_critical_speed(copy, model, req, us, progress);
            } catch (const Interrupted&) {
                if (pending) throw std::move(*pending);
                throw;
            }
            return out;
        },
        py::arg("study"), py::arg("v_from"), py::arg("v_to"), py::arg("tolerance") = 0.01,
        py::arg("steps") = 100, py::kw_only(), py::arg("formulation") = py::none(),
        "The lowest speed in [v_from, v_to] (study units; tolerance too) where a mode goes "
        "unstable (fr9dof critical-speed); the result is in study units. Ctrl-C stops it "
        "after the scan speed at hand (KeyboardInterrupt).");
    m.def(
        "critical_speed_json",
        [](StudyArg study, const RefArg<PyCritical, CriticalResultTag>& r, py::object v_from,
           py::object v_to, py::object tolerance, const Arg<int, StepsTag>& steps,
           const Arg<bool, LociTag>& loci, const FormulationArg& formulation) {
            const io::Study& s = study;
            const std::string unit = speed_unit(s.unit_system);
            io::CriticalSpeedRequest req;
            req.from = number_arg(v_from, "v_from", unit);
            req.to = number_arg(v_to, "v_to", unit);
            req.tolerance = number_arg(tolerance, "tolerance", unit);
            req.steps = *steps;
            req.loci = *loci;
            return io::critical_speed_json(s, analysis_options(s, formulation).model, (*r).r, req);
        },
        py::arg("study"), py::arg("result"), py::arg("v_from"), py::arg("v_to"),
        py::arg("tolerance") = 0.01, py::arg("steps") = 100, py::arg("loci") = false, py::kw_only(),
        py::arg("formulation") = py::none(), "The document of `fr9dof critical-speed --json`.");
}

}  // namespace fr9dof::python
