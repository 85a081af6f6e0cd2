// The files and texts of `fr9dof optimize` (io/optimize.hpp): the --json object, history.csv,
// summary.txt, the progress line, and the set of files with the optimized config and the
// convergence plot (plot wing).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../input/input.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/optimize.hpp"
#include "fr9dof/io/units.hpp"
#include "json_dom.hpp"
#include "number_text.hpp"

namespace fr9dof::io {
namespace {

using ojson = nlohmann::ordered_json;
using detail::number_or_null;

Dimension variable_dimension(const DesignVariable& v) {
    return design_path_dimension(v.paths.front()).value_or(Dimension::dimensionless);
}

double variable_in_units(const DesignVariable& v, double si, UnitSystem us) {
    return detail::clean_from_si(si, variable_dimension(v), us);
}

std::string variable_unit(const DesignVariable& v, UnitSystem us) {
    return std::string(unit_label(variable_dimension(v), us));
}

std::string term_label(const ObjectiveTerm& t) {
    const std::string what = t.quantity == ObjectiveQuantity::rms ? "rms " + t.name
                             : std::string(term_key(t.quantity)) + " " +
                                   (t.name.empty() ? std::string("max over points") : t.name);
    return what + " (" + to_string(t.input) + ")";
}

std::string constraint_label(const Study& s, const DesignConstraint& c) {
    const UnitSystem us = s.unit_system;
    switch (c.kind) {
        case ConstraintKind::critical_speed:
            return fmt::format("critical speed >= {} {}", format_number(constraint_to_units(c, c.bound, us)),
                               constraint_unit(c, us));
        case ConstraintKind::damping_ratio:
            return fmt::format("least damping ratio >= {}", format_number(c.bound));
        case ConstraintKind::lateral_to_vertical:
            return fmt::format("L/V ({}) <= {}", to_string(c.input), format_number(c.bound));
    }
    return "";
}

/// The objective text: a number and, for one term of weight 1, its unit.
std::string objective_unit(const Study& s) {
    const OptimizeSpec& o = *s.optimize;
    if (o.objective.terms.size() == 1 && o.weights.front() == 1.0)
        return term_unit(o.objective.terms.front(), s.unit_system);
    return "weighted";
}

/// One design variable's paths, value and unit, in the study's units.
ojson variable_json(const DesignVariable& v, double value, UnitSystem us) {
    return {{"paths", v.paths},
            {"value", number_or_null(variable_in_units(v, value, us))},
            {"unit", variable_unit(v, us)}};
}

ojson evaluation_json(const Study& s, const DesignEvaluation& e) {
    const OptimizeSpec& o = *s.optimize;
    const UnitSystem us = s.unit_system;
    ojson j = ojson::object();
    ojson vars = ojson::array();
    for (std::size_t k = 0; k < o.variables.size(); ++k)
        vars.push_back(variable_json(o.variables[k], e.values[k], us));
    j["variables"] = std::move(vars);
    j["objective"] = number_or_null(e.objective);
    j["feasible"] = e.feasible;
    if (!e.error.empty()) j["error"] = e.error;
    return j;
}

}  // namespace

std::string optimize_result_json(const Study& s, const OptimizeResult& r) {
    FR9DOF_CHECK(s.optimize.has_value(), "optimize_result_json: the study has no \"optimize\"");
    const OptimizeSpec& o = *s.optimize;
    const UnitSystem us = s.unit_system;
    ojson j = ojson::object();
    ojson vars = ojson::array();
    for (std::size_t k = 0; k < o.variables.size(); ++k) {
        const DesignVariable& v = o.variables[k];
        ojson var = variable_json(v, r.values[k], us);
        var["from"] = variable_in_units(v, v.lower, us);
        var["to"] = variable_in_units(v, v.upper, us);
        vars.push_back(std::move(var));
    }
    j["variables"] = std::move(vars);
    j["objective"] = number_or_null(r.best.objective);
    j["objective_unit"] = objective_unit(s);
    ojson terms = ojson::array();
    for (std::size_t k = 0; k < o.objective.terms.size(); ++k) {
        const ObjectiveTerm& t = o.objective.terms[k];
        ojson tj = ojson::object();
        tj[std::string(term_key(t.quantity))] =
            t.quantity != ObjectiveQuantity::rms && t.name.empty() ? std::string("max") : t.name;
        tj["input"] = to_string(t.input);
        tj["value"] = number_or_null(term_to_units(t, r.best.terms[k], us));
        tj["unit"] = term_unit(t, us);
        tj["weight"] = o.weights[k];
        terms.push_back(std::move(tj));
    }
    j["terms"] = std::move(terms);
    ojson cs = ojson::array();
    for (std::size_t i = 0; i < o.constraints.size(); ++i) {
        const DesignConstraint& c = o.constraints[i];
        const ConstraintState& st = r.constraints[i];
        ojson cj = ojson::object();
        cj["value"] = number_or_null(constraint_to_units(c, st.value, us));
        cj[c.kind == ConstraintKind::lateral_to_vertical ? "at_most" : "at_least"] =
            constraint_to_units(c, c.bound, us);
        cj["unit"] = constraint_unit(c, us);
        cj["margin"] = number_or_null(st.margin);
        cj["satisfied"] = st.satisfied;
        cj["active"] = st.active;
        if (st.beyond_range) cj["beyond_range"] = true;
        cs.push_back({{std::string(constraint_key(c.kind)), std::move(cj)}});
    }
    j["constraints"] = std::move(cs);
    j["least_damping_ratio_at_objective_speeds"] = number_or_null(r.best.objective_speeds_damping);
    j["status"] = std::string(to_string(r.status));
    j["message"] = r.message;
    j["iterations"] = r.evaluations;
    j["algorithm"] = std::string(to_string(o.algorithm));
    j["nlopt_result"] = r.nlopt_result;
    j["start"] = evaluation_json(s, r.start);
    return j.dump() + "\n";
}

std::string optimize_history_csv(const Study& s, const OptimizeResult& r) {
    FR9DOF_CHECK(s.optimize.has_value(), "optimize_history_csv: the study has no \"optimize\"");
    const OptimizeSpec& o = *s.optimize;
    const UnitSystem us = s.unit_system;
    std::string out = "evaluation";
    for (std::size_t k = 0; k < o.variables.size(); ++k)
        out += fmt::format(",variable_{} [{}]", k + 1, variable_unit(o.variables[k], us));
    out += fmt::format(",objective [{}]", objective_unit(s));
    for (std::size_t k = 0; k < o.objective.terms.size(); ++k)
        out += fmt::format(",term_{} {} [{}]", k + 1, std::string(term_key(o.objective.terms[k].quantity)),
                           term_unit(o.objective.terms[k], us));
    for (std::size_t i = 0; i < o.constraints.size(); ++i)
        out += fmt::format(",constraint_{} {} [{}]", i + 1, std::string(constraint_key(o.constraints[i].kind)),
                           constraint_unit(o.constraints[i], us));
    out += ",least_damping_ratio_at_objective_speeds [-],feasible,best_objective,error\n";
    double best = kNaN;
    for (const DesignEvaluation& e : r.history) {
        if (e.feasible && (std::isnan(best) || e.objective < best)) best = e.objective;
        out += std::to_string(e.index);
        auto cell = [&](double v) {
            out += ',';
            if (std::isfinite(v)) detail::append_csv_number(out, v);
        };
        for (std::size_t k = 0; k < o.variables.size(); ++k)
            cell(variable_in_units(o.variables[k], e.values[k], us));
        cell(e.objective);
        for (std::size_t k = 0; k < o.objective.terms.size(); ++k)
            cell(term_to_units(o.objective.terms[k], e.terms[k], us));
        for (std::size_t i = 0; i < o.constraints.size(); ++i)
            cell(constraint_to_units(o.constraints[i], e.constraints[i], us));
        cell(e.objective_speeds_damping);
        out += e.feasible ? ",true" : ",false";
        cell(best);
        out += ',';
        if (!e.error.empty()) {
            std::string text = e.error;
            std::replace(text.begin(), text.end(), '"', '\'');
            std::replace(text.begin(), text.end(), '\n', ' ');
            out += "\"" + text + "\"";
        }
        out += '\n';
    }
    return out;
}

std::string optimize_summary_text(const Study& s, const OptimizeResult& r) {
    FR9DOF_CHECK(s.optimize.has_value(), "optimize_summary_text: the study has no \"optimize\"");
    const OptimizeSpec& o = *s.optimize;
    const UnitSystem us = s.unit_system;
    std::string out;
    out += fmt::format("optimize: {} ({}), {} evaluations\n", std::string(to_string(r.status)),
                       std::string(to_string(o.algorithm)), r.evaluations);
    out += fmt::format("  {}\n", r.message);
    std::string speeds;
    for (double v : o.objective.speeds) speeds += (speeds.empty() ? "" : ", ") + format_number(speed_in_units(v, us));
    out += fmt::format("objective: {} at {} {}\n",
                       [&] {
                           std::string t;
                           for (std::size_t k = 0; k < o.objective.terms.size(); ++k)
                               t += (k ? " + " : "") +
                                    (o.weights[k] != 1.0 ? format_number(o.weights[k]) + " x " : std::string()) +
                                    term_label(o.objective.terms[k]);
                           return t;
                       }(),
                       speeds, unit_label(Dimension::speed, us));
    out += fmt::format("  start {} -> result {} [{}]\n", format_number(r.start.objective),
                       format_number(r.best.objective), objective_unit(s));
    out += "variables:\n";
    for (std::size_t k = 0; k < o.variables.size(); ++k) {
        const DesignVariable& v = o.variables[k];
        std::string paths;
        for (const auto& p : v.paths) paths += (paths.empty() ? "" : ", ") + p;
        const double lo = variable_in_units(v, v.lower, us), hi = variable_in_units(v, v.upper, us);
        const double x = variable_in_units(v, r.values[k], us);
        const double share = (r.values[k] - v.lower) / (v.upper - v.lower);
        out += fmt::format("  {}: {} -> {} {} (bounds {} .. {}{})\n", paths,
                           format_number(variable_in_units(v, r.start.values[k], us)),
                           format_number(x), variable_unit(v, us), format_number(lo),
                           format_number(hi),
                           share <= 1e-6 ? ", at the lower bound"
                           : share >= 1 - 1e-6 ? ", at the upper bound" : "");
    }
    if (!o.constraints.empty()) out += "constraints:\n";
    for (std::size_t i = 0; i < o.constraints.size(); ++i) {
        const DesignConstraint& c = o.constraints[i];
        const ConstraintState& st = r.constraints[i];
        const std::string value = format_number(constraint_to_units(c, st.value, us));
        out += fmt::format("  {}: {}{} {} - {}\n", constraint_label(s, c),
                           st.beyond_range ? (c.kind == ConstraintKind::critical_speed &&
                                                      st.satisfied
                                                  ? "above "
                                                  : "below ")
                                           : "",
                           value, constraint_unit(c, us),
                           !st.satisfied ? "VIOLATED"
                           : st.active   ? "active (holds with a margin of " +
                                             format_number(st.margin) + ")"
                                         : "inactive (margin " + format_number(st.margin) + ")");
    }
    out += fmt::format("stable at the objective speeds: {} (least damping ratio {})\n",
                       r.best.objective_speeds_damping > 0 ? "yes" : "NO",
                       format_number(r.best.objective_speeds_damping));
    return out;
}

std::string optimize_progress_text(const Study& s, const DesignEvaluation& e, double best,
                                   int max_evaluations) {
    (void)s;
    return fmt::format("optimize: evaluation {}/{}, objective {}{}, best {}", e.index,
                       max_evaluations, std::isfinite(e.objective) ? format_number(e.objective) : "-",
                       e.feasible ? "" : " (infeasible)",
                       std::isfinite(best) ? format_number(best) : "none feasible yet");
}

std::vector<OutputFile> render_optimize_outputs(const Study& study, const OptimizeResult& result) {
    std::vector<OutputFile> files;
    files.push_back({"optimized.json", write_config(optimized_study(study, result))});
    files.push_back({"history.csv", optimize_history_csv(study, result)});
    files.push_back({"convergence.svg", render_optimize_convergence_svg(study, result)});
    files.push_back({"summary.txt", optimize_summary_text(study, result)});
    files.push_back({"optimize.json", optimize_result_json(study, result)});
    return files;
}

}  // namespace fr9dof::io
