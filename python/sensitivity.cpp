// fr9dof.sensitivity (include/fr9dof/sensitivity.hpp, io/sensitivity.hpp): the exact
// derivatives of every rms, of the least damping ratio and of the critical speed, as
// `fr9dof sensitivity --json` gives them (a dict, values in the study's units), with the
// derivatives and elasticities also as NumPy arrays indexed (speed, input, quantity,
// parameter).
#include "bindings.hpp"

#include <cmath>

#include "fr9dof/io/sensitivity.hpp"

namespace fr9dof::python {

namespace {

double number_or_nan(py::handle h) { return h.is_none() ? kNaN : h.cast<double>(); }

/// (runs, inputs, quantities, parameters) of runs[r][key][input][quantity][parameter].
py::array_t<double> table_of(const py::list& runs, const char* key, const std::vector<std::string>& inputs,
                             const std::vector<std::string>& quantities,
                             const std::vector<std::string>& parameters) {
    const std::size_t nr = runs.size(), ni = inputs.size(), nq = quantities.size(), np = parameters.size();
    py::array_t<double> a({nr, ni, nq, np});
    auto v = a.mutable_unchecked<4>();
    for (std::size_t r = 0; r < nr; ++r) {
        const py::dict by_input = py::dict(runs[r])[key];
        for (std::size_t i = 0; i < ni; ++i) {
            const py::dict by_q = by_input[py::str(inputs[i])];
            for (std::size_t q = 0; q < nq; ++q) {
                const py::str qn(quantities[q]);
                const bool has = by_q.contains(qn);
                const py::dict by_p = has ? py::dict(by_q[qn]) : py::dict();
                for (std::size_t p = 0; p < np; ++p) {
                    const py::str pn(parameters[p]);
                    v(r, i, q, p) = has && by_p.contains(pn) ? number_or_nan(by_p[pn]) : kNaN;
                }
            }
        }
    }
    return a;
}

FR9DOF_PY_ARG(ParametersTag, "parameters",
              "a list of the config's parameter paths (str), e.g. ['/car_body/mass'], or None");

}  // namespace

void bind_sensitivity(py::module_& m) {
    m.def(
        "sensitivity",
        [](StudyArg study, const std::optional<py::object>& speeds_arg,
           const std::optional<Arg<std::vector<std::string>, ParametersTag>>& parameters,
           const std::optional<py::object>& critical_from_arg,
           const std::optional<py::object>& critical_to_arg, const FormulationArg& formulation) {
            const io::Study& s = study;
            const UnitSystem us = s.unit_system;
            const std::string speed_unit(unit_label(Dimension::speed, us));
            // Numbers as analyse and critical_speed take them (no str, no bool).
            std::optional<std::vector<double>> speeds;
            if (speeds_arg && !speeds_arg->is_none())
                speeds = array_to_vector(*speeds_arg, "speeds", speed_unit);
            const auto speed_of = [&](const std::optional<py::object>& a, const char* name) {
                return a && !a->is_none() ? std::optional<double>(number_arg(*a, name, speed_unit))
                                          : std::nullopt;
            };
            const std::optional<double> critical_from = speed_of(critical_from_arg, "critical_from");
            const std::optional<double> critical_to = speed_of(critical_to_arg, "critical_to");
            io::SensitivityRequest request;
            if (parameters) request.parameters = **parameters;
            (void)io::sensitivity_parameters_of(request.parameters.empty()
                                                    ? io::default_sensitivity_parameters()
                                                    : request.parameters,
                                                "parameters");
            if (speeds) {
                for (double v : *speeds) {
                    if (!(std::isfinite(v) && v > 0))
                        throw py::value_error("argument speeds[" + std::to_string(request.speeds.size()) +
                                              "]: value " + io::format_number(v) + " " +
                                              std::string(unit_label(Dimension::speed, us)) + " must be > 0");
                    request.speeds.push_back(to_si(v, Dimension::speed, us));
                }
            }
            if (critical_from || critical_to) {
                io::CriticalSpeedRequest cr{
                    critical_from.value_or(from_si(request.critical_from, Dimension::speed, us)),
                    critical_to.value_or(from_si(request.critical_to, Dimension::speed, us)), 0.01, 100,
                    false};
                io::check_critical_speed_request(cr, us);
                request.critical_from = to_si(cr.from, Dimension::speed, us);
                request.critical_to = to_si(cr.to, Dimension::speed, us);
            }
            const ModelOptions model = analysis_options(s, formulation).model;
            io::SensitivityStudy result;
            {
                py::gil_scoped_release release;
                result = io::compute_sensitivity(s, model, request);
            }
            py::dict out = py::module_::import("json").attr("loads")(io::sensitivity_json(s, result));
            std::vector<std::string> names;
            for (const auto& p : result.parameters) names.push_back(p.path);
            const std::vector<std::string> inputs = {"alignment", "crosslevel", "combined"};
            std::vector<std::string> quantities;
            for (const auto& q : quantity_names()) quantities.emplace_back(q);
            quantities.emplace_back("track_input");
            const py::list runs = out["runs"];
            py::dict arrays;
            py::array_t<double> speeds_out(py::ssize_t(runs.size()));
            {
                auto sp = speeds_out.mutable_unchecked<1>();
                for (std::size_t r = 0; r < runs.size(); ++r)
                    sp(py::ssize_t(r)) = py::dict(runs[r])["speed"].cast<double>();
            }
            arrays["speeds"] = speeds_out;
            arrays["inputs"] = py::cast(inputs);
            arrays["quantities"] = py::cast(quantities);
            arrays["parameters"] = py::cast(names);
            arrays["derivative"] = table_of(runs, "derivative", inputs, quantities, names);
            arrays["elasticity"] = table_of(runs, "elasticity", inputs, quantities, names);
            py::array_t<double> dvc(py::ssize_t(names.size())), evc(py::ssize_t(names.size()));
            {
                const py::dict c = out["critical_speed"];
                auto d = dvc.mutable_unchecked<1>();
                auto e = evc.mutable_unchecked<1>();
                const py::object dd = c["derivative"], ee = c["elasticity"];
                for (std::size_t p = 0; p < names.size(); ++p) {
                    const py::str pn(names[p]);
                    d(p) = dd.is_none() ? kNaN : number_or_nan(py::dict(dd)[pn]);
                    e(p) = ee.is_none() ? kNaN : number_or_nan(py::dict(ee)[pn]);
                }
            }
            arrays["critical_speed_derivative"] = dvc;
            arrays["critical_speed_elasticity"] = evc;
            out["arrays"] = arrays;
            return out;
        },
        py::arg("study"), py::arg("speeds") = py::none(), py::arg("parameters") = py::none(),
        py::kw_only(), py::arg("critical_from") = py::none(), py::arg("critical_to") = py::none(),
        py::arg("formulation") = py::none(),
        "Exact sensitivities (fr9dof sensitivity): a dict as `fr9dof sensitivity --json` "
        "prints it (parameters, runs with derivative/elasticity/rms/least_damping per input "
        "and quantity, critical_speed, unit_system, units; study units: a derivative is the "
        "quantity's unit per the parameter's unit), and 'arrays': 'derivative' and "
        "'elasticity' as NumPy arrays (speed, input, quantity, parameter) with their labels "
        "'speeds', 'inputs' (alignment, crosslevel, combined), 'quantities' (the 15 rms names "
        "and track_input), 'parameters'; 'critical_speed_derivative' and "
        "'critical_speed_elasticity' (parameter,). NaN where the JSON has null (no such value). "
        "speeds in the study's speed unit (default: the study's), parameters the config's "
        "paths (default: the suspension, the car body mass and creep/scale), the critical-speed "
        "search range in the study's speed unit (default 1 .. 300 m/s).");
}

}  // namespace fr9dof::python
