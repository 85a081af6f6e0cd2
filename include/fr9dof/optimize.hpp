/// @file optimize.hpp
/// @brief Suspension optimization: design variables with bounds, a ride or force objective
/// over speeds, critical-speed, damping and L/V constraints, solved by NLopt.
///
/// Problem (all values SI):
///
///     minimize    f(p) = sum_k w_k max_{V in speeds} q_k(p, V)
///     over        p_j in [lower_j, upper_j]           (design variable j; each sets its paths)
///     subject to  Vc(p)                  >= Vc_min    (critical_speed)
///                 min_{V} zeta_min(p, V) >= zeta_min  (damping_ratio, least over the modes)
///                 max_{V} max_i L_i/V(p, V) <= LV_max (lateral_to_vertical, axles i = 1..4)
///
/// q_k is an RMS of one of the 15 response quantities (analysis.hpp, quantity_names()) for
/// an input, or Sperling's lateral Wz or the ISO 2631-1 a_w at a body point (the largest
/// over the points when no point is named; extended_response.hpp). Vc is critical_speed()
/// of stability.hpp over the constraint's search range, zeta = -Re(s)/|s| of every
/// eigenvalue s (stability.hpp), L/V extended_responses()'s expected maximum lateral force of
/// each axle over the static wheel load.
///
/// A design is also required to be stable at every objective speed (the forced response is
/// meaningless at an unstable speed, analysis.hpp): that constraint is always added.
///
/// Numerics: NLopt works on scaled variables x_j = (p_j - lower_j) / (upper_j - lower_j) in
/// [0, 1], on f / |f(start)| and on the constraints as relative margins, e.g.
/// (Vc_min - Vc) / Vc_min <= 0. The result is the best *feasible* design evaluated (every
/// constraint holding, stable at the objective speeds), never an infeasible point NLopt ended
/// on; when no evaluated design was feasible the status is `infeasible` and the result is the
/// least infeasible design, flagged as such. Derivative-free COBYLA (NLopt's LN_COBYLA) is
/// the default; the gradient methods (LD_SLSQP, LD_MMA) take the exact gradients of
/// sensitivity.hpp (speed_sensitivity(), extended_sensitivity() for Wz, a_w and L/V,
/// critical_speed_sensitivity(): forward-mode derivatives of the builders, never finite
/// differences), available for every kind of term and constraint when every path is a
/// vehicle field or a track constant of an input without a table and the car has no creep
/// form (gradients_available()); otherwise algorithm_problems() refuses them. With a gradient
/// method the critical speed is the sensitivity's Newton-refined Vc, the RMS values, ride
/// indices, L/V and least damping ratios the sensitivity's own (the analysis's, to rounding).
///
/// A design variable is applied as a sweep's value axis (sweep.hpp, sweep_case()): several
/// tied paths take the same value, and with a creep form its F11..F33 are derived again for
/// each design.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/analysis.hpp"
#include "fr9dof/creep.hpp"
#include "fr9dof/export.hpp"
#include "fr9dof/extended_response.hpp"
#include "fr9dof/track_table.hpp"
#include "fr9dof/vehicle.hpp"

namespace fr9dof {

/// @brief One design variable: a value in [lower, upper] given to every one of its paths.
struct DesignVariable {
    /// Paths of parameter_fields(), track_fields() or (with a creep form) creep_form_fields(),
    /// e.g. {"front_suspension/lateral_stiffness", "rear_suspension/lateral_stiffness"}; all
    /// of one dimension; at least one.
    std::vector<std::string> paths;
    double lower = 0;  ///< lower bound [SI unit of the paths]
    double upper = 0;  ///< upper bound [SI unit of the paths], > lower
    double start = 0;  ///< start value [SI unit of the paths], in [lower, upper]
};

/// @brief What an objective term measures.
enum class ObjectiveQuantity {
    rms,            ///< RMS of a response quantity [SI unit of the quantity]
    sperling_wz,    ///< Sperling's lateral Wz at a body point [-]
    iso2631_wd_rms  ///< ISO 2631-1 Wd-weighted RMS lateral acceleration at a body point [m/s^2]
};

/// @brief One term w * max over the speeds (and, for a ride index without a point, over the
/// body points) of a quantity.
struct ObjectiveTerm {
    ObjectiveQuantity quantity = ObjectiveQuantity::rms;
    /// rms: a name of quantity_names() ("car_body_lateral", "axle_1_lateral_force", ...);
    /// sperling_wz / iso2631_wd_rms: a body point name, or empty for the largest over the
    /// points.
    std::string name;
    /// The input: alignment, crosslevel or both combined (coherence from the ride options).
    ExtendedInput input = ExtendedInput::alignment;
    double weight = 1;  ///< w [1/unit of the quantity], finite and > 0
};

/// @brief The objective: the weighted sum of its terms, each the largest over `speeds`.
struct Objective {
    std::vector<ObjectiveTerm> terms;  ///< at least one
    std::vector<double> speeds;        ///< [m/s], at least one
};

/// @brief Which constraint.
enum class ConstraintKind {
    critical_speed,      ///< Vc >= bound [m/s]
    damping_ratio,       ///< least damping ratio of the modes at each speed >= bound [-]
    lateral_to_vertical  ///< largest expected L/V of the axles at each speed <= bound [-]
};

/// @brief One constraint.
struct DesignConstraint {
    ConstraintKind kind = ConstraintKind::critical_speed;
    double bound = 0;  ///< at least (critical_speed [m/s], damping_ratio [-]), at most (L/V [-])
    /// damping_ratio, lateral_to_vertical: the speeds [m/s] (at least one).
    std::vector<double> speeds;
    /// lateral_to_vertical: the input whose expected maximum is taken (default combined).
    ExtendedInput input = ExtendedInput::combined;
    /// critical_speed: the search range [m/s]; 0 = bound / 4 and 4 bound. A Vc above the
    /// range counts as the range's top (satisfied when that is >= bound), below it as its
    /// bottom (violated).
    double search_from = 0;
    double search_to = 0;
};

/// @brief The optimizers.
enum class OptimizeAlgorithm {
    cobyla,  ///< NLopt LN_COBYLA: derivative-free, linear approximations in a trust region
    slsqp,   ///< NLopt LD_SLSQP: sequential quadratic programming, exact gradients
    mma      ///< NLopt LD_MMA: method of moving asymptotes, exact gradients
};

/// @brief "cobyla", "slsqp", "mma".
FR9DOF_API std::string_view to_string(OptimizeAlgorithm a) noexcept;

/// @brief The car, the track and the analysis a design is evaluated with, and the problem.
struct FR9DOF_API OptimizeProblem {
    VehicleParams vehicle{};               ///< the base car [SI]; the variables change it
    TrackSpectra track{};                  ///< the spectra [SI]
    std::optional<CreepForm> creep;        ///< the creep form F11..F33 come from, if any
    std::vector<double> f_hz;              ///< the grid [Hz] (validate_grid)
    AnalysisOptions analysis;              ///< formulation, corrections, gravity, guards
    /// Body points, coherence and peak duration for ride indices, combined inputs and L/V
    /// (empty body_points: default_body_points() of each design's car).
    ExtendedOptions ride;
    std::vector<DesignVariable> variables;       ///< at least one
    Objective objective;
    std::vector<DesignConstraint> constraints;   ///< may be empty

    /// @brief Every broken rule: no variables, a variable without paths, an unknown path or
    /// paths of different dimensions, a path in two variables, bounds not finite or reversed,
    /// a start outside the bounds; no objective term or speed, an unknown rms name or body
    /// point, a weight not > 0; a speed not > 0; a constraint bound not finite, a damping or
    /// L/V constraint without speeds, a bad search range; the base parameters' and the
    /// analysis and ride options' own problems. Fields are named as in a config,
    /// "variables[0].paths[1]", "objective.terms[0].name", "constraints[1].bound", ...
    std::vector<ParameterProblem> problems() const;
};

/// @brief Whether exact gradients exist for every term and constraint of `problem` (see the
/// file comment): what slsqp and mma need.
FR9DOF_API bool gradients_available(const OptimizeProblem& problem);

/// @brief One evaluation of a design: what the optimizer saw.
struct DesignEvaluation {
    int index = 0;                      ///< 1-based evaluation number
    std::vector<double> values;         ///< design variable values [SI]
    double objective = 0;               ///< f [SI unit of the terms, weighted]
    std::vector<double> terms;          ///< per term: max over speeds (and points) [SI]
    std::vector<double> constraints;    ///< per constraint: Vc [m/s], zeta [-] or L/V [-]
    /// Per constraint: the value lies outside the search range (critical_speed: the Vc is
    /// above search_to or below search_from and `constraints` holds that end).
    std::vector<bool> beyond_range;
    /// Least damping ratio at the objective speeds [-] (< 0: unstable there).
    double objective_speeds_damping = 0;
    /// With a gradient method: d objective / d value_j [objective per SI unit of variable j],
    /// d constraint_i / d value_j (row i), d objective_speeds_damping / d value_j; empty
    /// otherwise.
    std::vector<double> objective_gradient;
    std::vector<std::vector<double>> constraint_gradients;
    std::vector<double> damping_gradient;
    bool feasible = false;              ///< every constraint holds and stable at the speeds
    double infeasibility = 0;           ///< largest relative constraint violation [-], 0 if feasible
    std::string error;                  ///< non-empty when the design could not be evaluated
};

/// @brief Called after every evaluation, with the best feasible objective so far (NaN before
/// the first feasible design).
using OptimizeProgress = std::function<void(const DesignEvaluation& e, double best_objective)>;

/// @brief How optimize() runs (Ceres Solver::Options style).
struct FR9DOF_API OptimizeOptions {
    OptimizeAlgorithm algorithm = OptimizeAlgorithm::cobyla;
    int max_evaluations = 200;          ///< evaluations of the design, >= 1 (<= 100000)
    /// Stop when a step changes every scaled variable by less than this [-] (x in [0, 1]).
    double x_tolerance = 1e-5;
    /// Stop when a step changes f by less than this share of |f| [-].
    double f_tolerance = 1e-8;
    /// A constraint is *active* at the result when its relative margin is at most this [-]
    /// (e.g. Vc - Vc_min <= 1e-3 Vc_min).
    double active_tolerance = 1e-3;
    /// Bracket width of the critical speed searches [m/s], > 0.
    double critical_speed_tolerance = 1e-3;
    OptimizeProgress progress;          ///< may be empty
    /// Polled after every evaluation: true stops the optimization, keeping the best design
    /// found (status interrupted). May be empty.
    std::function<bool()> interrupted;

    /// @brief Every broken rule: max_evaluations, tolerances not finite or not > 0.
    std::vector<ParameterProblem> problems() const;
};

/// @brief The rule between a problem and the options: a gradient algorithm on a problem
/// without exact gradients (gradients_available()), field "algorithm".
FR9DOF_API std::vector<ParameterProblem> algorithm_problems(const OptimizeProblem& problem,
                                                            const OptimizeOptions& options);

/// @brief How an optimization ended.
enum class OptimizeStatus {
    converged,        ///< NLopt's x or f tolerance reached, the result feasible
    max_evaluations,  ///< stopped at max_evaluations, the result feasible
    interrupted,      ///< stopped by OptimizeOptions::interrupted, the result the best feasible
    infeasible        ///< no evaluated design met every constraint: the result is not a solution
};
/// @brief "converged", "max_evaluations", "interrupted", "infeasible".
FR9DOF_API std::string_view to_string(OptimizeStatus s) noexcept;

/// @brief One constraint at the result.
struct ConstraintState {
    double value = 0;       ///< Vc [m/s], zeta [-] or L/V [-]
    double margin = 0;      ///< relative margin [-]: (value - bound)/|bound| (at least),
                            ///< (bound - value)/|bound| (at most); >= 0 when it holds
    bool satisfied = false; ///< margin >= 0
    bool active = false;    ///< satisfied and margin <= active_tolerance
    bool beyond_range = false;  ///< as DesignEvaluation::beyond_range
};

/// @brief The outcome of optimize().
struct OptimizeResult {
    OptimizeStatus status = OptimizeStatus::infeasible;
    std::vector<double> values;                ///< the best design [SI]
    DesignEvaluation best;                     ///< its evaluation
    DesignEvaluation start;                    ///< the start design's evaluation
    std::vector<ConstraintState> constraints;  ///< per constraint, at the best design
    VehicleParams vehicle{};                   ///< the best design's car [SI]
    TrackSpectra track{};                      ///< its spectra [SI]
    std::vector<DesignEvaluation> history;     ///< every evaluation, in order
    int evaluations = 0;
    std::string nlopt_result;  ///< NLopt's return code, e.g. "NLOPT_XTOL_REACHED"
    std::string message;       ///< one line, lower case: how it ended and what it means
};

/// @brief The car and spectra of design `values` [SI] (DesignVariable::paths set, creep
/// derived again). @throws InvalidParameter for a bad path or creep input
FR9DOF_API void apply_design(const OptimizeProblem& problem, const std::vector<double>& values,
                             VehicleParams& vehicle, TrackSpectra& track);

/// @brief Evaluates design `values` [SI]: the objective terms and the constraints.
/// A design that cannot be analysed (an invalid parameter, a singular system) comes back with
/// `error` set and feasible false.
FR9DOF_API DesignEvaluation evaluate_design(const OptimizeProblem& problem,
                                            const std::vector<double>& values,
                                            const OptimizeOptions& options = {});

/// @brief Minimizes the objective over the design variables subject to the constraints.
/// @throws InvalidParameter listing every problem of problem.problems() and
/// options.problems() before anything runs; fr9dof::Error when NLopt fails to start
FR9DOF_API OptimizeResult optimize(const OptimizeProblem& problem, const OptimizeOptions& options);

}  // namespace fr9dof
