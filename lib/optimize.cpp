// Suspension optimization (include/fr9dof/optimize.hpp): a design is applied as a sweep case
// (sweep_case(): tied paths, creep derived again), evaluated by analyse_speed(),
// extended_responses(), eigenvalues() and critical_speed(), and handed to NLopt on scaled
// variables. The best feasible design evaluated is the result, whatever NLopt ends on.
#include "fr9dof/optimize.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include "fr9dof/error.hpp"
#include "fr9dof/frequency_grid.hpp"
#include "fr9dof/sensitivity.hpp"
#include "fr9dof/stability.hpp"
#include "fr9dof/sweep.hpp"

namespace fr9dof {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string idx(const char* what, std::size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }

std::optional<Dimension> path_dimension(const std::string& path) {
    for (const auto& f : parameter_fields())
        if (f.path == path) return f.dimension;
    for (const auto& f : track_fields())
        if (f.path == path) return f.dimension;
    if (const CreepFormField* c = find_creep_form_field(path)) return c->dimension;
    return std::nullopt;
}

int quantity_column(const std::string& name) {
    const auto& names = quantity_names();
    for (int q = 0; q < kQuantities; ++q)
        if (names[std::size_t(q)] == name) return q;
    return -1;
}

/// The sweep definition that sets variable j to values[j] (one case, speed unused).
SweepDefinition design_sweep(const OptimizeProblem& p, const std::vector<double>& values) {
    SweepDefinition def;
    def.speeds = {1.0};
    def.creep = p.creep;
    for (std::size_t j = 0; j < p.variables.size(); ++j) {
        SweepAxis a;
        a.name = idx("variables", j);
        a.paths = p.variables[j].paths;
        a.kind = AxisKind::value;
        a.values = {values[j]};
        def.axes.push_back(std::move(a));
    }
    return def;
}

double least_damping_ratio(const VehicleParams& car, double speed, const ModelOptions& model) {
    const Vector18c s = eigenvalues(build_model(car, speed, model));
    double least = kInf;
    for (int i = 0; i < kStates; ++i) {
        const double mag = std::abs(s(i));
        const double zeta = mag > 0 ? -s(i).real() / mag : 0.0;
        least = std::min(least, zeta);
    }
    return least;
}

bool at_least(ConstraintKind k) { return k != ConstraintKind::lateral_to_vertical; }

/// Scale of a constraint's relative margin.
double constraint_scale(const DesignConstraint& c) {
    const double b = std::abs(c.bound);
    if (c.kind == ConstraintKind::damping_ratio) return std::max(b, 0.01);
    return b > 0 ? b : 1.0;
}

/// Relative margin of a constraint value (>= 0 when it holds).
double margin_of(const DesignConstraint& c, double value) {
    const double m = at_least(c.kind) ? value - c.bound : c.bound - value;
    return m / constraint_scale(c);
}

/// Damping ratio margin of the implicit "stable at the objective speeds" constraint.
constexpr double kStabilityScale = 0.01;

bool needs_extended(const OptimizeProblem& p) {
    for (const auto& t : p.objective.terms)
        if (t.quantity != ObjectiveQuantity::rms || t.input == ExtendedInput::combined) return true;
    return false;
}

}  // namespace

std::string_view to_string(OptimizeAlgorithm a) noexcept {
    switch (a) {
        case OptimizeAlgorithm::cobyla: return "cobyla";
        case OptimizeAlgorithm::slsqp: return "slsqp";
        case OptimizeAlgorithm::mma: return "mma";
    }
    return "cobyla";
}

std::string_view to_string(OptimizeStatus s) noexcept {
    switch (s) {
        case OptimizeStatus::converged: return "converged";
        case OptimizeStatus::max_evaluations: return "max_evaluations";
        case OptimizeStatus::interrupted: return "interrupted";
        case OptimizeStatus::infeasible: return "infeasible";
    }
    return "infeasible";
}

std::vector<ParameterProblem> OptimizeProblem::problems() const {
    std::vector<ParameterProblem> out;
    auto add = [&](std::string field, double value, std::string rule) {
        out.push_back({std::move(field), value, std::move(rule)});
    };
    if (variables.empty()) add("variables", 0, "must list at least one design variable");
    std::map<std::string, std::size_t> owner;
    bool variables_ok = true;
    for (std::size_t j = 0; j < variables.size(); ++j) {
        const DesignVariable& v = variables[j];
        const std::string base = idx("variables", j);
        if (v.paths.empty()) {
            add(base + ".paths", 0, "must list at least one parameter path");
            variables_ok = false;
        }
        std::optional<Dimension> dim;
        for (std::size_t k = 0; k < v.paths.size(); ++k) {
            const std::string field = base + ".paths" + "[" + std::to_string(k) + "]";
            const auto d = path_dimension(v.paths[k]);
            if (!d) {
                add(field, kNaN, "\"" + v.paths[k] + "\" is not a parameter path");
                variables_ok = false;
                continue;
            }
            if (dim && *d != *dim) {
                add(field, kNaN, "all paths of one variable must have the same dimension");
                variables_ok = false;
            }
            dim = d;
            if (auto [it, fresh] = owner.emplace(v.paths[k], j); !fresh) {
                add(field, kNaN,
                    "\"" + v.paths[k] + "\" is already set by variables[" +
                        std::to_string(it->second) + "]");
                variables_ok = false;
            }
        }
        if (!std::isfinite(v.lower)) add(base + ".from", v.lower, "must be finite");
        if (!std::isfinite(v.upper)) add(base + ".to", v.upper, "must be finite");
        if (!std::isfinite(v.start)) add(base + ".start", v.start, "must be finite");
        if (std::isfinite(v.lower) && std::isfinite(v.upper) && !(v.upper > v.lower)) {
            add(base + ".to", v.upper, "must be > from (the bounds are reversed or equal)");
            variables_ok = false;
        } else if (std::isfinite(v.start) && (v.start < v.lower || v.start > v.upper)) {
            add(base + ".start", v.start, "must lie within [from, to]");
            variables_ok = false;
        }
        if (!std::isfinite(v.lower) || !std::isfinite(v.upper) || !std::isfinite(v.start))
            variables_ok = false;
    }

    if (objective.terms.empty()) add("objective", 0, "must have at least one term");
    for (std::size_t k = 0; k < objective.terms.size(); ++k) {
        const ObjectiveTerm& t = objective.terms[k];
        const std::string base = idx("objective.terms", k);
        if (!(std::isfinite(t.weight) && t.weight > 0)) add(base + ".weight", t.weight, "must be > 0");
        if (t.quantity == ObjectiveQuantity::rms) {
            if (quantity_column(t.name) < 0)
                add(base + ".name", kNaN, "\"" + t.name + "\" is not a response quantity name");
        } else if (!t.name.empty()) {
            const auto points =
                ride.body_points.empty() ? default_body_points(vehicle) : ride.body_points;
            const bool known = std::any_of(points.begin(), points.end(),
                                           [&](const BodyPoint& b) { return b.name == t.name; });
            if (!known) add(base + ".point", kNaN, "\"" + t.name + "\" is not a body point");
        }
    }
    if (objective.speeds.empty()) add("objective.speeds", 0, "must list at least one speed");
    for (std::size_t i = 0; i < objective.speeds.size(); ++i)
        if (!(std::isfinite(objective.speeds[i]) && objective.speeds[i] > 0))
            add(idx("objective.speeds", i), objective.speeds[i], "must be > 0");

    for (std::size_t i = 0; i < constraints.size(); ++i) {
        const DesignConstraint& c = constraints[i];
        const std::string base = idx("constraints", i);
        if (!std::isfinite(c.bound)) add(base + ".bound", c.bound, "must be finite");
        if (c.kind == ConstraintKind::critical_speed) {
            if (!(c.bound > 0)) add(base + ".bound", c.bound, "a critical speed must be > 0");
            const double from = c.search_from > 0 ? c.search_from : c.bound / 4;
            const double to = c.search_to > 0 ? c.search_to : c.bound * 4;
            if (c.search_from < 0 || c.search_to < 0 || !(to > from) || !std::isfinite(to))
                add(base + ".search", to, "the search range must satisfy 0 < from < to");
            else if (c.bound > 0 && (c.bound < from || c.bound > to))
                add(base + ".bound", c.bound, "must lie inside the search range");
        } else {
            if (c.speeds.empty()) add(base + ".speeds", 0, "must list at least one speed");
            for (std::size_t s = 0; s < c.speeds.size(); ++s)
                if (!(std::isfinite(c.speeds[s]) && c.speeds[s] > 0))
                    add(base + ".speeds[" + std::to_string(s) + "]", c.speeds[s], "must be > 0");
            if (c.kind == ConstraintKind::lateral_to_vertical && !(c.bound > 0))
                add(base + ".bound", c.bound, "an L/V limit must be > 0");
        }
    }

    for (auto& p : analysis.problems()) out.push_back({"analysis." + p.field, p.value, p.rule});
    for (auto& p : ride.problems()) out.push_back({"ride." + p.field, p.value, p.rule});
    try {
        validate_grid(f_hz);
    } catch (const InvalidParameter& e) {
        for (const auto& p : e.problems()) out.push_back({"f_hz." + p.field, p.value, p.rule});
    } catch (const Error& e) {
        add("f_hz", kNaN, e.what());
    }

    // The base car and the designs at the start and at each variable's bounds (the others
    // at their start): sweep_problems() checks the paths against the creep form and every
    // rule of the parameters.
    if (variables_ok) {
        std::vector<double> start;
        for (const auto& v : variables) start.push_back(v.start);
        auto check = [&](const SweepDefinition& def, const std::string& tag) {
            for (auto& p : sweep_problems(vehicle, track, def))
                out.push_back({tag + p.field, p.value, p.rule});
        };
        check(design_sweep(*this, start), "start: ");
        for (std::size_t j = 0; j < variables.size(); ++j) {
            SweepDefinition def = design_sweep(*this, start);
            def.axes[j].values = {variables[j].lower, variables[j].upper};
            for (std::size_t k = 0; k < def.axes.size(); ++k)
                if (k != j) def.axes[k].paths = {};  // only variable j moves
            def.axes.erase(std::remove_if(def.axes.begin(), def.axes.end(),
                                          [](const SweepAxis& a) { return a.paths.empty(); }),
                           def.axes.end());
            VehicleParams base = vehicle;
            TrackSpectra base_track = track;
            // The others at their start values.
            std::vector<double> others = start;
            try {
                apply_design(*this, others, base, base_track);
            } catch (const Error&) {
                continue;  // reported by the start check
            }
            for (auto& p : sweep_problems(base, base_track, def))
                out.push_back({"bounds: " + p.field, p.value, p.rule});
        }
    }
    return out;
}

std::vector<ParameterProblem> OptimizeOptions::problems() const {
    std::vector<ParameterProblem> out;
    if (max_evaluations < 1 || max_evaluations > 100000)
        out.push_back({"max_evaluations", double(max_evaluations), "must be 1 .. 100000"});
    auto positive = [&](const char* field, double v) {
        if (!(std::isfinite(v) && v > 0)) out.push_back({field, v, "must be > 0"});
    };
    positive("x_tolerance", x_tolerance);
    positive("f_tolerance", f_tolerance);
    positive("active_tolerance", active_tolerance);
    positive("critical_speed_tolerance", critical_speed_tolerance);
    return out;
}

bool gradients_available(const OptimizeProblem& p) {
    if (p.creep) return false;
    for (const auto& v : p.variables)
        for (const auto& path : v.paths) {
            const auto s = find_sensitivity_parameter(path);
            if (!s) return false;
            if (s->kind == SensitivityKind::speed || s->kind == SensitivityKind::creep_scale)
                return false;
            if (s->kind == SensitivityKind::track && p.track.tabulated()) return false;
        }
    return true;
}

std::vector<ParameterProblem> algorithm_problems(const OptimizeProblem& problem,
                                                 const OptimizeOptions& options) {
    std::vector<ParameterProblem> out;
    if (options.algorithm != OptimizeAlgorithm::cobyla && !gradients_available(problem))
        out.push_back({"algorithm", kNaN,
                       std::string("\"") + std::string(to_string(options.algorithm)) +
                           "\" needs exact gradients of every objective term and constraint: "
                           "they exist for vehicle and track paths of a car without a creep "
                           "form (its F11..F33 follow the design); use \"cobyla\""});
    return out;
}

void apply_design(const OptimizeProblem& problem, const std::vector<double>& values,
                  VehicleParams& vehicle, TrackSpectra& track) {
    FR9DOF_CHECK(values.size() == problem.variables.size(),
                 "apply_design: " + std::to_string(values.size()) + " values for " +
                     std::to_string(problem.variables.size()) + " variables");
    SweepCase c = sweep_case(problem.vehicle, problem.track, design_sweep(problem, values), 0);
    vehicle = std::move(c.vehicle);
    track = std::move(c.track);
}

namespace {
/// The values and exact gradients of a gradient method (sensitivity.hpp): the terms, the
/// least damping ratios and the critical speeds from the sensitivities, d/d value_j the sum
/// over the variable's tied paths.
void exact_gradients(const OptimizeProblem& p, const OptimizeOptions& options,
                     const VehicleParams& car, const TrackSpectra& track, DesignEvaluation& e,
                     double& zeta) {
    const std::size_t n = p.variables.size();
    std::vector<std::string> paths;
    std::vector<std::size_t> owner;
    for (std::size_t j = 0; j < n; ++j)
        for (const auto& path : p.variables[j].paths) {
            paths.push_back(path);
            owner.push_back(j);
        }
    const std::vector<SensitivityParameter> params = sensitivity_parameters(paths);
    auto per_variable = [&](auto d_of_param) {
        std::vector<double> g(n, 0.0);
        for (std::size_t i = 0; i < params.size(); ++i) g[owner[i]] += d_of_param(i);
        return g;
    };
    SensitivityOptions so;
    so.analysis = p.analysis;
    so.analysis.check_stability = false;
    so.coherence = p.ride.coherence;
    std::map<double, SpeedSensitivity> at;
    auto sens_at = [&](double v) -> const SpeedSensitivity& {
        auto it = at.find(v);
        if (it == at.end()) it = at.emplace(v, speed_sensitivity(car, track, v, p.f_hz, params, so)).first;
        return it->second;
    };
    ExtendedSensitivityOptions xo;
    xo.analysis = so.analysis;
    xo.extended = p.ride;
    std::map<double, ExtendedSensitivity> xat;
    auto ext_at = [&](double v) -> const ExtendedSensitivity& {
        auto it = xat.find(v);
        if (it == xat.end())
            it = xat.emplace(v, extended_sensitivity(car, track, v, p.f_hz, params, xo)).first;
        return it->second;
    };
    e.objective = 0;
    e.objective_gradient.assign(n, 0.0);
    for (std::size_t k = 0; k < p.objective.terms.size(); ++k) {
        const ObjectiveTerm& t = p.objective.terms[k];
        const int c = quantity_column(t.name);
        double worst = -kInf;
        std::vector<double> g;
        for (double v : p.objective.speeds) {
            if (t.quantity != ObjectiveQuantity::rms) {
                // The largest ride index over the points (evaluate_design's choice).
                for (const BodyPointSensitivity& b : ext_at(v).body_points) {
                    if (!t.name.empty() && b.point.name != t.name) continue;
                    const ScalarSensitivity& ri = t.quantity == ObjectiveQuantity::sperling_wz
                                                      ? b.sperling_wz[std::size_t(t.input)]
                                                      : b.iso2631_wd_rms[std::size_t(t.input)];
                    if (ri.value > worst) {
                        worst = ri.value;
                        g = per_variable([&](std::size_t i) { return ri.derivative[i]; });
                    }
                }
                continue;
            }
            const SpeedSensitivity& s = sens_at(v);
            const RmsSensitivity& r = t.input == ExtendedInput::alignment    ? s.alignment
                                      : t.input == ExtendedInput::crosslevel ? s.crosslevel
                                                                             : s.combined;
            const double q = r.rms[std::size_t(c)];
            if (q > worst) {
                worst = q;
                g = per_variable([&](std::size_t i) { return r.derivative[i][std::size_t(c)]; });
            }
        }
        FR9DOF_CHECK(std::isfinite(worst), "objective term " + std::to_string(k) + " is not finite");
        e.terms[k] = worst;
        e.objective += t.weight * worst;
        for (std::size_t j = 0; j < n; ++j) e.objective_gradient[j] += t.weight * g[j];
    }
    auto least_damping = [&](const std::vector<double>& speeds, std::vector<double>& g) {
        double least = kInf;
        for (double v : speeds) {
            const SpeedSensitivity& s = sens_at(v);
            if (s.least_damping.damping_ratio < least) {
                least = s.least_damping.damping_ratio;
                g = per_variable([&](std::size_t i) { return s.least_damping.derivative[i]; });
            }
        }
        return least;
    };
    zeta = least_damping(p.objective.speeds, e.damping_gradient);
    e.objective_speeds_damping = zeta;
    e.constraint_gradients.assign(p.constraints.size(), std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < p.constraints.size(); ++i) {
        const DesignConstraint& c = p.constraints[i];
        if (c.kind == ConstraintKind::damping_ratio) {
            e.constraints[i] = least_damping(c.speeds, e.constraint_gradients[i]);
        } else if (c.kind == ConstraintKind::lateral_to_vertical) {
            double worst = -kInf;
            for (double v : c.speeds)
                for (const ScalarSensitivity& lv : ext_at(v).lateral_to_vertical[std::size_t(c.input)])
                    if (lv.value > worst) {
                        worst = lv.value;
                        e.constraint_gradients[i] = per_variable([&](std::size_t j) { return lv.derivative[j]; });
                    }
            e.constraints[i] = worst;
        } else if (c.kind == ConstraintKind::critical_speed) {
            const double from = c.search_from > 0 ? c.search_from : c.bound / 4;
            const double to = c.search_to > 0 ? c.search_to : c.bound * 4;
            CriticalSpeedOptions search;
            search.model = p.analysis.model;
            search.tolerance_m_per_s = options.critical_speed_tolerance;
            const CriticalSpeedSensitivity r = critical_speed_sensitivity(car, from, to, params, search);
            if (r.found) {
                e.constraints[i] = r.critical_speed;
                e.beyond_range[i] = false;
                e.constraint_gradients[i] = per_variable([&](std::size_t k) { return r.derivative[k]; });
            }  // else: the bracket value of evaluate_design, gradient 0 (outside the range)
        }
    }
}

}  // namespace

DesignEvaluation evaluate_design(const OptimizeProblem& p, const std::vector<double>& values,
                                 const OptimizeOptions& options) {
    DesignEvaluation e;
    e.values = values;
    e.terms.assign(p.objective.terms.size(), kNaN);
    e.constraints.assign(p.constraints.size(), kNaN);
    e.beyond_range.assign(p.constraints.size(), false);
    e.objective = kNaN;
    e.objective_speeds_damping = kNaN;
    try {
        VehicleParams car{};
        TrackSpectra track{};
        apply_design(p, values, car, track);
        car.validate();
        AnalysisOptions analysis = p.analysis;
        analysis.check_stability = false;  // least_damping_ratio() below
        const bool extended = needs_extended(p);

        // Speed results of the objective speeds and the L/V speeds, computed once each.
        std::map<double, std::pair<SpeedResult, std::optional<ExtendedResponses>>> at;
        auto result_at = [&](double v, bool ext) -> auto& {
            auto it = at.find(v);
            if (it == at.end())
                it = at.emplace(v, std::make_pair(analyse_speed(car, track, v, p.f_hz, analysis),
                                                  std::optional<ExtendedResponses>{}))
                         .first;
            if (ext && !it->second.second)
                it->second.second = extended_responses(it->second.first, p.ride);
            return it->second;
        };

        double f = 0;
        for (std::size_t k = 0; k < p.objective.terms.size(); ++k) {
            const ObjectiveTerm& t = p.objective.terms[k];
            double worst = -kInf;
            for (double v : p.objective.speeds) {
                auto& [r, x] = result_at(v, extended);
                double q = kNaN;
                if (t.quantity == ObjectiveQuantity::rms) {
                    const int c = quantity_column(t.name);
                    if (t.input == ExtendedInput::alignment)
                        q = r.alignment.rms[std::size_t(c)];
                    else if (t.input == ExtendedInput::crosslevel)
                        q = r.crosslevel.rms[std::size_t(c)];
                    else
                        q = x->inputs[std::size_t(ExtendedInput::combined)].rms[std::size_t(c)];
                } else {
                    for (const BodyPointRide& b : x->body_points) {
                        if (!t.name.empty() && b.point.name != t.name) continue;
                        const RideIndex& ri = t.quantity == ObjectiveQuantity::sperling_wz
                                                  ? b.sperling_wz[std::size_t(t.input)]
                                                  : b.iso2631_wd_rms[std::size_t(t.input)];
                        FR9DOF_CHECK(ri.valid, "the grid has fewer than 2 points in the ride "
                                               "index's band at body point " + b.point.name);
                        q = std::isnan(q) ? ri.value : std::max(q, ri.value);
                    }
                }
                FR9DOF_CHECK(std::isfinite(q), "objective term " + std::to_string(k) +
                                                   " is not finite at speed " + std::to_string(v));
                worst = std::max(worst, q);
            }
            e.terms[k] = worst;
            f += t.weight * worst;
        }
        e.objective = f;

        double zeta = kInf;
        for (double v : p.objective.speeds)
            zeta = std::min(zeta, least_damping_ratio(car, v, p.analysis.model));
        e.objective_speeds_damping = zeta;

        for (std::size_t i = 0; i < p.constraints.size(); ++i) {
            const DesignConstraint& c = p.constraints[i];
            switch (c.kind) {
                case ConstraintKind::critical_speed: {
                    const double from = c.search_from > 0 ? c.search_from : c.bound / 4;
                    const double to = c.search_to > 0 ? c.search_to : c.bound * 4;
                    CriticalSpeedOptions search;
                    search.model = p.analysis.model;
                    search.tolerance_m_per_s = options.critical_speed_tolerance;
                    const CriticalSpeedResult r = critical_speed(car, from, to, search);
                    if (r.status == CriticalSpeedStatus::found) {
                        e.constraints[i] = *r.critical_speed;
                    } else if (r.status == CriticalSpeedStatus::none_in_range) {
                        e.constraints[i] = to;
                        e.beyond_range[i] = true;
                    } else {
                        e.constraints[i] = from;
                        e.beyond_range[i] = true;
                    }
                    break;
                }
                case ConstraintKind::damping_ratio: {
                    double least = kInf;
                    for (double v : c.speeds)
                        least = std::min(least, least_damping_ratio(car, v, p.analysis.model));
                    e.constraints[i] = least;
                    break;
                }
                case ConstraintKind::lateral_to_vertical: {
                    double worst = -kInf;
                    for (double v : c.speeds) {
                        auto& [r, x] = result_at(v, true);
                        (void)r;
                        for (double lv : x->lateral_to_vertical[std::size_t(c.input)])
                            worst = std::max(worst, lv);
                    }
                    FR9DOF_CHECK(std::isfinite(worst), "L/V is not finite");
                    e.constraints[i] = worst;
                    break;
                }
            }
        }

        if (options.algorithm != OptimizeAlgorithm::cobyla) exact_gradients(p, options, car, track, e, zeta);

        double violation = zeta > 0 ? 0.0 : -zeta / kStabilityScale + 1e-12;
        for (std::size_t i = 0; i < p.constraints.size(); ++i)
            violation = std::max(violation, -margin_of(p.constraints[i], e.constraints[i]));
        e.infeasibility = std::max(0.0, violation);
        e.feasible = e.infeasibility == 0.0 && zeta > 0;
    } catch (const Error& err) {
        e.error = err.what();
        e.feasible = false;
        e.infeasibility = kInf;
    }
    return e;
}

namespace {

/// The state NLopt's callbacks share: the cache of the last design and the best so far.
struct Run {
    const OptimizeProblem* problem = nullptr;
    const OptimizeOptions* options = nullptr;
    nlopt_opt opt = nullptr;
    double f_scale = 1;
    std::vector<DesignEvaluation> history;
    int best = -1;            ///< index into history of the best feasible design
    int least_infeasible = -1;
    bool interrupted = false;

    std::vector<double> values_of(const double* x) const {
        std::vector<double> v(problem->variables.size());
        for (std::size_t j = 0; j < v.size(); ++j) {
            const DesignVariable& d = problem->variables[j];
            const double s = std::clamp(x[j], 0.0, 1.0);
            v[j] = s == 1.0 ? d.upper : d.lower + s * (d.upper - d.lower);
        }
        return v;
    }

    const DesignEvaluation& at(const double* x) {
        const std::vector<double> v = values_of(x);
        if (!history.empty() && history.back().values == v) return history.back();
        DesignEvaluation e = evaluate_design(*problem, v, *options);
        e.index = int(history.size()) + 1;
        history.push_back(std::move(e));
        const int i = int(history.size()) - 1;
        const DesignEvaluation& h = history.back();
        if (h.feasible && (best < 0 || h.objective < history[std::size_t(best)].objective)) best = i;
        if (h.error.empty() &&
            (least_infeasible < 0 ||
             h.infeasibility < history[std::size_t(least_infeasible)].infeasibility))
            least_infeasible = i;
        if (options->progress)
            options->progress(h, best < 0 ? kNaN : history[std::size_t(best)].objective);
        if (options->interrupted && options->interrupted()) {
            interrupted = true;
            if (opt != nullptr) nlopt_force_stop(opt);
        }
        return history.back();
    }
};

double range_of(const Run& run, unsigned j) {
    const DesignVariable& v = run.problem->variables[j];
    return v.upper - v.lower;
}

double objective_cb(unsigned n, const double* x, double* grad, void* data) {
    Run& run = *static_cast<Run*>(data);
    const DesignEvaluation& e = run.at(x);
    if (grad != nullptr)
        for (unsigned j = 0; j < n; ++j)
            grad[j] = e.error.empty() && !e.objective_gradient.empty()
                          ? e.objective_gradient[j] * range_of(run, j) / run.f_scale
                          : 0.0;
    if (!e.error.empty()) return 1e3;  // a design that cannot be analysed: far worse than any
    return e.objective / run.f_scale;
}

void constraints_cb(unsigned m, double* result, unsigned n, const double* x, double* grad,
                    void* data) {
    Run& run = *static_cast<Run*>(data);
    const DesignEvaluation& e = run.at(x);
    const auto& cs = run.problem->constraints;
    for (unsigned i = 0; i < m; ++i) {
        if (!e.error.empty()) {
            result[i] = 1.0;
            continue;
        }
        if (i < cs.size())
            result[i] = -margin_of(cs[i], e.constraints[i]);
        else  // stable at the objective speeds: zeta > 0
            result[i] = -e.objective_speeds_damping / kStabilityScale;
    }
    if (grad == nullptr) return;
    for (unsigned i = 0; i < m; ++i)
        for (unsigned j = 0; j < n; ++j) {
            double d = 0;
            if (e.error.empty() && !e.damping_gradient.empty()) {
                if (i < cs.size()) {
                    const double sign = at_least(cs[i].kind) ? -1.0 : 1.0;
                    d = sign * e.constraint_gradients[i][j] / constraint_scale(cs[i]);
                } else {
                    d = -e.damping_gradient[j] / kStabilityScale;
                }
            }
            grad[i * n + j] = d * range_of(run, j);
        }
}

const char* nlopt_result_name(nlopt_result r) {
    switch (r) {
        case NLOPT_FAILURE: return "NLOPT_FAILURE";
        case NLOPT_INVALID_ARGS: return "NLOPT_INVALID_ARGS";
        case NLOPT_OUT_OF_MEMORY: return "NLOPT_OUT_OF_MEMORY";
        case NLOPT_ROUNDOFF_LIMITED: return "NLOPT_ROUNDOFF_LIMITED";
        case NLOPT_FORCED_STOP: return "NLOPT_FORCED_STOP";
        case NLOPT_SUCCESS: return "NLOPT_SUCCESS";
        case NLOPT_STOPVAL_REACHED: return "NLOPT_STOPVAL_REACHED";
        case NLOPT_FTOL_REACHED: return "NLOPT_FTOL_REACHED";
        case NLOPT_XTOL_REACHED: return "NLOPT_XTOL_REACHED";
        case NLOPT_MAXEVAL_REACHED: return "NLOPT_MAXEVAL_REACHED";
        case NLOPT_MAXTIME_REACHED: return "NLOPT_MAXTIME_REACHED";
        default: return "NLOPT_UNKNOWN";
    }
}

}  // namespace

OptimizeResult optimize(const OptimizeProblem& problem, const OptimizeOptions& options) {
    {
        auto problems = problem.problems();
        for (auto& q : options.problems()) problems.push_back(std::move(q));
        for (auto& q : algorithm_problems(problem, options)) problems.push_back(std::move(q));
        if (!problems.empty()) throw InvalidParameter(std::move(problems));
    }
    const unsigned n = unsigned(problem.variables.size());
    std::vector<double> x(n);
    for (unsigned j = 0; j < n; ++j) {
        const DesignVariable& d = problem.variables[j];
        x[j] = (d.start - d.lower) / (d.upper - d.lower);
    }

    Run run;
    run.problem = &problem;
    run.options = &options;
    // The start first: its objective scales f for NLopt (and NLopt's first call hits it).
    const DesignEvaluation& start = run.at(x.data());
    if (start.error.empty() && std::isfinite(start.objective) && std::abs(start.objective) > 0)
        run.f_scale = std::abs(start.objective);

    const nlopt_algorithm algorithm = options.algorithm == OptimizeAlgorithm::slsqp ? NLOPT_LD_SLSQP
                                      : options.algorithm == OptimizeAlgorithm::mma ? NLOPT_LD_MMA
                                                                                    : NLOPT_LN_COBYLA;
    nlopt_result code = NLOPT_FORCED_STOP;
    if (!run.interrupted && options.max_evaluations > 1) {
        nlopt_opt opt = nlopt_create(algorithm, n);
        FR9DOF_CHECK(opt != nullptr, "optimize: NLopt could not create its optimizer");
        run.opt = opt;
        std::vector<double> lower(n, 0.0), upper(n, 1.0);
        nlopt_set_lower_bounds(opt, lower.data());
        nlopt_set_upper_bounds(opt, upper.data());
        nlopt_set_min_objective(opt, objective_cb, &run);
        const unsigned m = unsigned(problem.constraints.size()) + 1;
        std::vector<double> tol(m, 0.0);
        nlopt_add_inequality_mconstraint(opt, m, constraints_cb, &run, tol.data());
        nlopt_set_xtol_rel(opt, 0.0);
        nlopt_set_xtol_abs1(opt, options.x_tolerance);
        nlopt_set_ftol_rel(opt, options.f_tolerance);
        nlopt_set_maxeval(opt, options.max_evaluations);
        // COBYLA's first trust region: a tenth of each range.
        nlopt_set_initial_step1(opt, 0.1);
        double f = 0;
        code = nlopt_optimize(opt, x.data(), &f);
        nlopt_destroy(opt);
        run.opt = nullptr;
        if (code < 0 && code != NLOPT_FORCED_STOP && code != NLOPT_ROUNDOFF_LIMITED)
            FR9DOF_CHECK(!run.history.empty(),
                         std::string("optimize: NLopt failed: ") + nlopt_result_name(code));
    } else if (!run.interrupted) {
        code = NLOPT_MAXEVAL_REACHED;
    }

    OptimizeResult out;
    out.nlopt_result = nlopt_result_name(code);
    out.evaluations = int(run.history.size());
    out.start = run.history.front();
    const int chosen = run.best >= 0 ? run.best : (run.least_infeasible >= 0 ? run.least_infeasible : 0);
    out.best = run.history[std::size_t(chosen)];
    out.values = out.best.values;
    if (out.best.error.empty()) apply_design(problem, out.values, out.vehicle, out.track);
    else {
        out.vehicle = problem.vehicle;
        out.track = problem.track;
    }
    for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
        ConstraintState s;
        s.value = out.best.constraints[i];
        s.margin = std::isnan(s.value) ? kNaN : margin_of(problem.constraints[i], s.value);
        s.satisfied = s.margin >= 0;
        s.active = s.satisfied && s.margin <= options.active_tolerance && !out.best.beyond_range[i];
        s.beyond_range = out.best.beyond_range[i];
        out.constraints.push_back(s);
    }
    out.history = std::move(run.history);

    const std::string evaluations = std::to_string(out.evaluations) + " evaluations";
    if (run.best < 0) {
        out.status = OptimizeStatus::infeasible;
        out.message = "infeasible: none of the " + evaluations +
                      " met every constraint (and stability at the objective speeds); the "
                      "design reported is the least infeasible one, not a solution";
        if (run.interrupted) out.message += " (interrupted)";
    } else if (run.interrupted || code == NLOPT_FORCED_STOP) {
        out.status = OptimizeStatus::interrupted;
        out.message = "interrupted after " + evaluations + ": the best feasible design found so "
                      "far, not converged";
    } else if (code == NLOPT_MAXEVAL_REACHED) {
        out.status = OptimizeStatus::max_evaluations;
        out.message = "stopped at the limit of " + evaluations +
                      ": the best feasible design found, not converged";
    } else {
        out.status = OptimizeStatus::converged;
        out.message = "converged after " + evaluations + " (" + out.nlopt_result + ")";
    }
    if (out.status != OptimizeStatus::infeasible && !out.start.feasible)
        out.message += "; the start design was infeasible";
    return out;
}

}  // namespace fr9dof
