// Suspension optimization (fr9dof/optimize.hpp, io/optimize.hpp, `fr9dof optimize`): the
// optimizer against dense scans of the same evaluations, the critical-speed constraint active
// at a two-variable optimum against a 30 x 30 grid, the optimized config re-run through the
// library, the located errors of the "optimize" object, an infeasible problem, the CLI.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/io.hpp"
#include "support/approx.hpp"
#include "support/cli.hpp"
#include "support/files.hpp"
#include "support/sample_config.hpp"
#include "support/temp_dir.hpp"

using namespace fr9dof;
using fr9dof::test::sample_with;
using fr9dof::test::within_rel;
using ojson = nlohmann::ordered_json;

namespace {

/// The sample car at 40 ft/s on a coarse grid (10 points per decade: the tests evaluate
/// hundreds of designs), with `optimize` as its "optimize" object.
io::Study study_with(const ojson& optimize) {
    return io::parse_config(
        sample_with({{"speeds", {40}},
                     {"frequency_grid",
                      {{"kind", "fr9dof"}, {"fstart_hz", 0.1}, {"points_per_decade", 10}, {"fstop_hz", 20}}},
                     {"optimize", optimize}}),
        "optimize.json");
}

const ojson kWarp = {{"paths", {"front_suspension/warp_stiffness", "rear_suspension/warp_stiffness"}},
                     {"from", 3e5},
                     {"to", 3e6},
                     {"start", 2e6}};
const ojson kLateral = {
    {"paths", {"front_suspension/lateral_stiffness", "rear_suspension/lateral_stiffness"}},
    {"from", 6000},
    {"to", 60000},
    {"start", 24000}};
const ojson kBodyLateral = {{"rms", "car_body_lateral"}, {"input", "alignment"}, {"speeds", {40}}};

/// The messages of the IoErrors a config raises ("WHERE: MESSAGE" each), or "" when it loads.
std::string load_errors(const ojson& optimize) {
    try {
        study_with(optimize);
    } catch (const io::IoErrors& e) {
        std::string all;
        for (const auto& err : e.errors()) all += err.located() + "\n";
        return all;
    } catch (const io::IoError& e) {
        return e.located() + "\n";
    }
    return "";
}

}  // namespace

TEST_CASE("optimize: one variable equals the minimum of a dense scan within its step",
          "[optimize]") {
    // The car body's lateral RMS at 40 ft/s against the warp stiffness of both trucks has an
    // interior minimum (near 9.3e5 lb ft/rad): the scan and the optimizer must agree on it.
    const io::Study study = study_with({{"variables", {kWarp}}, {"objective", kBodyLateral}});
    const OptimizeProblem problem = io::optimize_problem(study);
    const OptimizeResult r = optimize(problem, io::optimize_options(study));
    REQUIRE(r.status == OptimizeStatus::converged);

    const double lo = problem.variables[0].lower, hi = problem.variables[0].upper;
    const int n = 271;  // step (hi - lo) / 270 = 1e4 lb ft/rad
    const double step = (hi - lo) / (n - 1);
    double best_f = std::numeric_limits<double>::infinity(), best_x = kNaN;
    for (int i = 0; i < n; ++i) {
        const double x = lo + step * i;
        const DesignEvaluation e = evaluate_design(problem, {x});
        REQUIRE(e.error.empty());
        if (e.objective < best_f) best_f = e.objective, best_x = x;
    }
    INFO("scan minimum " << best_f << " at " << best_x << " N m/rad, optimizer " << r.best.objective
                         << " at " << r.values[0]);
    REQUIRE(best_x > lo + step);  // interior: the problem tests the optimizer, not a bound
    REQUIRE(best_x < hi - step);
    CHECK(std::abs(r.values[0] - best_x) <= step);
    CHECK(r.best.objective <= best_f * (1 + 1e-12));
    // The scan's neighbours bracket the optimizer's value (it is not far below the scan).
    CHECK(r.best.objective >= best_f * (1 - 1e-3));
}

TEST_CASE("optimize: two variables, critical speed active at the optimum, no worse than a 30x30 grid",
          "[optimize]") {
    // Unconstrained, the optimum's critical speed is about 95 ft/s; asking for 100 ft/s
    // makes the constraint active.
    const ojson opt = {{"variables", {kWarp, kLateral}},
                       {"objective", kBodyLateral},
                       {"constraints", {{{"critical_speed", {{"at_least", 100}, {"from", 60}, {"to", 160}}}}}}};
    const io::Study study = study_with(opt);
    const OptimizeProblem problem = io::optimize_problem(study);
    const OptimizeResult r = optimize(problem, io::optimize_options(study));
    REQUIRE(r.status == OptimizeStatus::converged);
    REQUIRE(r.constraints.size() == 1);
    const double vc_min = to_si(100, Dimension::speed, UnitSystem::US);
    INFO("Vc " << r.best.constraints[0] << " m/s, bound " << vc_min << " m/s");
    CHECK(r.best.constraints[0] >= vc_min);  // the constraint holds at the result
    CHECK(r.constraints[0].satisfied);
    CHECK(r.constraints[0].active);
    CHECK(r.best.feasible);

    double grid_best = std::numeric_limits<double>::infinity();
    int feasible = 0;
    const int n = 30;
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) {
            std::vector<double> x(2);
            for (int j = 0; j < 2; ++j) {
                const auto& v = problem.variables[std::size_t(j)];
                x[std::size_t(j)] = v.lower + (v.upper - v.lower) * (j == 0 ? i : k) / (n - 1);
            }
            const DesignEvaluation e = evaluate_design(problem, x);
            if (e.feasible) {
                ++feasible;
                grid_best = std::min(grid_best, e.objective);
            }
        }
    INFO("grid best " << grid_best << " of " << feasible << " feasible points, optimizer "
                      << r.best.objective);
    REQUIRE(feasible > 0);
    REQUIRE(feasible < n * n);  // the constraint cuts the grid
    CHECK(r.best.objective <= grid_best);
}

TEST_CASE("optimize: the optimized config, read back, reproduces the objective and the constraint",
          "[optimize]") {
    const ojson opt = {{"variables", {kWarp}},
                       {"objective", kBodyLateral},
                       {"constraints", {{{"critical_speed", {{"at_least", 100}, {"from", 60}, {"to", 160}}}}}}};
    const io::Study study = study_with(opt);
    const OptimizeResult r = optimize(io::optimize_problem(study), io::optimize_options(study));
    REQUIRE(r.best.feasible);
    const std::string text = io::write_config(io::optimized_study(study, r));
    const io::Study again = io::parse_config(text, "optimized.json");

    // The objective: the RMS of results.json's column at the objective speed, in ft.
    const SpeedResult s = analyse_speed(again.vehicle, again.track, again.speeds.at(0), again.f_hz,
                                        again.analysis);
    const double rms_ft = s.alignment.rms[6] * io::rms_from_si_multiplier(6, TrackInput::alignment,
                                                                          UnitSystem::US);
    CHECK(within_rel(rms_ft, r.best.objective, 1e-12, 0.0));
    // The constraint: `critical-speed` over the same range (its default tolerance, 0.01 ft/s).
    CriticalSpeedOptions cs;
    cs.model = again.analysis.model;
    const CriticalSpeedResult c = critical_speed(again.vehicle, to_si(60, Dimension::speed, UnitSystem::US),
                                                 to_si(160, Dimension::speed, UnitSystem::US), cs);
    REQUIRE(c.critical_speed);
    CHECK(std::abs(*c.critical_speed - r.best.constraints[0]) <= 0.01 * us::foot_m);
    // The written config keeps the problem, starting at the optimum.
    REQUIRE(again.optimize);
    CHECK(within_rel(again.optimize->variables[0].start, r.values[0], 1e-15, 0.0));
}

TEST_CASE("optimize: SLSQP gets the exact gradients and ends on a feasible design",
          "[optimize]") {
    // The gradients the optimizer gets are sensitivity.hpp's: against central differences of
    // the objective and of the critical speed (relative step 1e-5) first.
    const ojson opt = {{"variables", {kWarp}},
                       {"objective", kBodyLateral},
                       {"constraints", {{{"critical_speed", {{"at_least", 100}, {"from", 60}, {"to", 160}}}}}},
                       {"solver", {{"algorithm", "slsqp"}}}};
    const io::Study study = study_with(opt);
    const OptimizeProblem problem = io::optimize_problem(study);
    REQUIRE(gradients_available(problem));
    const OptimizeOptions o = io::optimize_options(study);
    REQUIRE(o.algorithm == OptimizeAlgorithm::slsqp);
    const double x = 1.5e6 * 1.3558179483314004;  // lb ft/rad -> N m/rad
    const DesignEvaluation e = evaluate_design(problem, {x}, o);
    REQUIRE(e.objective_gradient.size() == 1);
    const double h = 1e-5 * x;
    const DesignEvaluation up = evaluate_design(problem, {x + h}, o), down = evaluate_design(problem, {x - h}, o);
    CHECK(within_rel(e.objective_gradient[0], (up.objective - down.objective) / (2 * h), 1e-5, 0.0));
    CHECK(within_rel(e.constraint_gradients[0][0], (up.constraints[0] - down.constraints[0]) / (2 * h),
                     1e-3, 0.0));

    // SLSQP itself: its result is a feasible design no worse than the start. Known limit: it
    // approaches the active constraint from outside, so the best feasible design it evaluated
    // can stop short of the constrained optimum that COBYLA reaches (docs/design-studies.md).
    const OptimizeResult r = optimize(problem, o);
    INFO("slsqp " << r.values[0] << " N m/rad after " << r.evaluations << " evaluations");
    REQUIRE(r.best.feasible);
    CHECK(r.best.constraints[0] >= to_si(100, Dimension::speed, UnitSystem::US));
    CHECK(r.best.objective <= r.start.objective);
}

TEST_CASE("optimize: SLSQP on a Wz objective and an L/V constraint gets exact gradients",
          "[optimize]") {
    // The objective (largest floor Wz, both inputs combined) and the L/V constraint with the
    // gradients of extended_sensitivity(): against central differences of evaluate_design's
    // own values (relative step 1e-5).
    const ojson opt = {{"variables", {kLateral}},
                       {"objective", {{"sperling_wz", "max"}, {"input", "combined"}, {"speeds", {40, 60}}}},
                       {"constraints", {{{"lateral_to_vertical", {{"at_most", 0.4}, {"speeds", {40}}}}}}},
                       {"solver", {{"algorithm", "slsqp"}}}};
    const io::Study study = study_with(opt);
    const OptimizeProblem problem = io::optimize_problem(study);
    REQUIRE(gradients_available(problem));
    const OptimizeOptions o = io::optimize_options(study);
    OptimizeOptions cobyla = o;
    cobyla.algorithm = OptimizeAlgorithm::cobyla;
    for (const double lb_ft : {15000.0, 40000.0}) {
        const double x = lb_ft * 14.593902937206364;  // lb/ft -> N/m
        const DesignEvaluation e = evaluate_design(problem, {x}, o);
        REQUIRE(e.error.empty());
        REQUIRE(e.objective_gradient.size() == 1);
        // The gradient method's values are the sensitivity's, equal to the analysis's.
        const DesignEvaluation plain = evaluate_design(problem, {x}, cobyla);
        CHECK(within_rel(e.objective, plain.objective, 1e-12, 0.0));
        CHECK(within_rel(e.constraints[0], plain.constraints[0], 1e-12, 0.0));
        const double h = 1e-5 * x;
        const DesignEvaluation up = evaluate_design(problem, {x + h}, cobyla),
                               down = evaluate_design(problem, {x - h}, cobyla);
        INFO("lateral stiffness " << lb_ft << " lb/ft");
        CHECK(within_rel(e.objective_gradient[0], (up.objective - down.objective) / (2 * h), 1e-6, 0.0));
        CHECK(within_rel(e.constraint_gradients[0][0], (up.constraints[0] - down.constraints[0]) / (2 * h),
                         1e-6, 0.0));
    }
    // SLSQP itself: a feasible design no worse than the start, and no worse than COBYLA's
    // within its x tolerance's worth of objective.
    const OptimizeResult r = optimize(problem, o);
    const OptimizeResult c = optimize(problem, cobyla);
    INFO("slsqp " << r.values[0] << " after " << r.evaluations << ", cobyla " << c.values[0] << " after "
                  << c.evaluations);
    REQUIRE(r.best.feasible);
    CHECK(r.best.constraints[0] <= 0.4);
    CHECK(r.best.objective <= r.start.objective);
    CHECK(r.best.objective <= c.best.objective * (1 + 1e-4));
}

TEST_CASE("optimize: an infeasible constraint gives an infeasible result, not an optimum",
          "[optimize]") {
    // No warp stiffness in the range gives a critical speed of 150 ft/s.
    const ojson opt = {{"variables", {kWarp}},
                       {"objective", kBodyLateral},
                       {"constraints", {{{"critical_speed", {{"at_least", 150}, {"from", 60}, {"to", 160}}}}}},
                       {"solver", {{"max_evaluations", 40}}}};
    const io::Study study = study_with(opt);
    const OptimizeResult r = optimize(io::optimize_problem(study), io::optimize_options(study));
    CHECK(r.status == OptimizeStatus::infeasible);
    CHECK_FALSE(r.best.feasible);
    CHECK_FALSE(r.constraints[0].satisfied);
    CHECK(r.message.find("infeasible") == 0);
    CHECK(io::optimize_result_json(study, r).find("\"status\":\"infeasible\"") != std::string::npos);
}

TEST_CASE("optimize: an interruption keeps the best feasible design found", "[optimize]") {
    const io::Study study = study_with({{"variables", {kWarp}}, {"objective", kBodyLateral}});
    OptimizeOptions o = io::optimize_options(study);
    int calls = 0;
    o.interrupted = [&] { return ++calls >= 5; };
    const OptimizeResult r = optimize(io::optimize_problem(study), o);
    CHECK(r.status == OptimizeStatus::interrupted);
    CHECK(r.evaluations == 5);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& e : r.history)
        if (e.feasible) best = std::min(best, e.objective);
    CHECK(r.best.objective == best);
}

TEST_CASE("optimize: the \"optimize\" object's errors are located", "[optimize]") {
    SECTION("unknown path, with did-you-mean") {
        const std::string m = load_errors(
            {{"variables", {{{"paths", {"front_suspension/lateral_stifness"}}, {"from", 1}, {"to", 2}}}},
             {"objective", kBodyLateral}});
        CHECK(m.find("optimize.json: /optimize/variables/0/paths/0: \"front_suspension/lateral_stifness\" "
                     "is not a parameter path (did you mean 'front_suspension/lateral_stiffness'?)") !=
              std::string::npos);
    }
    SECTION("reversed bounds") {
        ojson v = kWarp;
        v["from"] = 3e6;
        v["to"] = 3e5;
        const std::string m = load_errors({{"variables", {v}}, {"objective", kBodyLateral}});
        CHECK(m.find("/optimize/variables/0/to: value 300000 lb ft/rad must be > from (3000000 lb "
                     "ft/rad): the bounds are reversed") != std::string::npos);
    }
    SECTION("start outside the bounds") {
        ojson v = kWarp;
        v["start"] = 4e6;
        const std::string m = load_errors({{"variables", {v}}, {"objective", kBodyLateral}});
        CHECK(m.find("/optimize/variables/0/start: value 4000000 lb ft/rad lies outside the bounds "
                     "[300000, 3000000] lb ft/rad") != std::string::npos);
    }
    SECTION("no variables") {
        const std::string m = load_errors({{"variables", ojson::array()}, {"objective", kBodyLateral}});
        CHECK(m.find("/optimize/variables: expected a non-empty list of design variables") !=
              std::string::npos);
    }
    SECTION("unknown objective and rms name") {
        std::string m = load_errors({{"variables", {kWarp}}, {"objective", {{"speeds", {40}}}}});
        CHECK(m.find("/optimize/objective: unknown objective") != std::string::npos);
        m = load_errors({{"variables", {kWarp}}, {"objective", {{"rms", "car_body_lateal"}}}});
        CHECK(m.find("/optimize/objective/rms: \"car_body_lateal\" is not a response quantity "
                     "(the rms names of results.json) (did you mean 'car_body_lateral'?)") !=
              std::string::npos);
    }
    SECTION("a bound that breaks a parameter rule") {
        ojson v = kWarp;
        v["from"] = -1e5;
        const std::string m = load_errors({{"variables", {v}}, {"objective", kBodyLateral}});
        CHECK(m.find("optimize.json: /optimize/variables/0: at a bound of the variable: "
                     "front_suspension/warp_stiffness: value -100000 lb ft/rad") != std::string::npos);
    }
    SECTION("gradient algorithms need exact gradients: a ride index has them, a creep form not") {
        // Wz, a_w and L/V have exact gradients (extended_sensitivity()): slsqp loads.
        const ojson wz = {{"variables", {kWarp}},
                          {"objective", {{"sperling_wz", "max"}}},
                          {"constraints", {{{"lateral_to_vertical", {{"at_most", 0.4}, {"speeds", {40}}}}}}},
                          {"solver", {{"algorithm", "slsqp"}}}};
        CHECK(load_errors(wz) == "");
        CHECK(load_errors({{"variables", {kWarp}},
                           {"objective", kBodyLateral},
                           {"solver", {{"algorithm", "slsqp"}}}}) == "");
        // A creep form re-derives F11..F33 from each design: no exact gradient, refused.
        const io::Study study = study_with(wz);
        OptimizeProblem problem = io::optimize_problem(study);
        problem.creep = CreepForm{};
        CHECK_FALSE(gradients_available(problem));
        const auto refused = algorithm_problems(problem, io::optimize_options(study));
        REQUIRE(refused.size() == 1);
        CHECK(refused[0].rule.find("\"slsqp\" needs exact gradients") != std::string::npos);
    }
}

TEST_CASE("optimize: the config writes back and reads the same problem", "[optimize]") {
    const ojson opt = {
        {"variables", {kWarp, kLateral}},
        {"objective",
         {{"sum", {{{"rms", "car_body_lateral"}, {"weight", 100}},
                   {{"sperling_wz", "max"}, {"input", "combined"}, {"weight", 0.5}}}},
          {"speeds", {40, 60}}}},
        {"constraints",
         {{{"critical_speed", {{"at_least", 84}}}},
          {{"damping_ratio", {{"at_least", 0.02}, {"speeds", {40, 70}}}}},
          {{"lateral_to_vertical", {{"at_most", 0.4}, {"speeds", {40}}}}}}}};
    const io::Study a = study_with(opt);
    const io::Study b = io::parse_config(io::write_config(a), "again.json");
    REQUIRE(b.optimize);
    CHECK(io::write_config(a) == io::write_config(b));
    const auto& s = *b.optimize;
    CHECK(s.variables.size() == 2);
    CHECK(s.objective.terms.size() == 2);
    CHECK(s.weights == std::vector<double>{100, 0.5});
    CHECK(s.constraints.size() == 3);
    // Weights carry the factor to the config's units: 100 per ft of rms in SI terms.
    CHECK(within_rel(s.objective.terms[0].weight, 100 / us::foot_m, 1e-15, 0.0));
    // One evaluation of the whole problem: every term and constraint finite.
    const DesignEvaluation e = evaluate_design(io::optimize_problem(b), {s.variables[0].start, s.variables[1].start});
    REQUIRE(e.error.empty());
    for (double t : e.terms) CHECK(std::isfinite(t));
    for (double c : e.constraints) CHECK(std::isfinite(c));
}

#ifdef FR9DOF_CLI_PATH
TEST_CASE("optimize: the CLI writes the optimum and prints the --json result", "[optimize][cli]") {
    fr9dof::test::TempDir dir("fr9dof_optimize");
    fr9dof::test::write_text(dir / "in.json",
                             sample_with({{"speeds", {40}},
                                          {"frequency_grid",
                                           {{"kind", "fr9dof"}, {"fstart_hz", 0.1}, {"points_per_decade", 10}, {"fstop_hz", 20}}},
                                          {"optimize",
                                           {{"variables", {kWarp}},
                                            {"objective", kBodyLateral},
                                            {"constraints", {{{"critical_speed", {{"at_least", 100}, {"from", 60}, {"to", 160}}}}}}}}}));
    const auto run = fr9dof::test::run_cli_captured(
        {"optimize", (dir / "in.json").string(), "-o", (dir / "out").string(), "--json"}, dir.path());
    INFO(run.err);
    REQUIRE(run.code == 0);
    const auto j = nlohmann::json::parse(run.out);
    CHECK(j.at("status") == "converged");
    CHECK(j.at("variables").at(0).at("paths").size() == 2);
    const double vc = j.at("constraints").at(0).at("critical_speed").at("value").get<double>();
    CHECK(vc >= 100);
    CHECK(j.at("constraints").at(0).at("critical_speed").at("active") == true);
    CHECK(j.at("iterations").get<int>() >= 2);
    for (const char* f : {"optimized.json", "history.csv", "convergence.svg", "summary.txt", "optimize.json"})
        CHECK(std::filesystem::exists(dir / "out" / f));
    // The optimized config is loadable by every command: critical-speed gives the same Vc.
    const auto cs = fr9dof::test::run_cli_captured(
        {"critical-speed", (dir / "out" / "optimized.json").string(), "--from", "60", "--to", "160",
         "--json"},
        dir.path());
    REQUIRE(cs.code == 0);
    const auto c = nlohmann::json::parse(cs.out);
    CHECK(std::abs(c.at("critical_speed").get<double>() - vc) <= 0.01);
    // history.csv: one row per evaluation after the header.
    const std::string history = fr9dof::test::read_text(dir / "out" / "history.csv");
    CHECK(std::count(history.begin(), history.end(), '\n') == j.at("iterations").get<int>() + 1);
}
#endif
