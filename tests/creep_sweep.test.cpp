// Sweeps over the inputs of a creep form (issue 14; include/fr9dof/sweep.hpp "Creep forms",
// docs/batch.md, docs/config.md): each case derives F11..F33 again from its own inputs.
//
// References: the manual's eqs. 9-12 evaluated here from their printed constants (P in lb);
// a `run` of the same config with the four derived numbers typed in (the io path that
// `fr9dof creep --json` prints); Kalker's theory from the library function directly.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fr9dof/creep.hpp"
#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/io.hpp"
#include "support/approx.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

using fr9dof::test::within_rel;
namespace fs = std::filesystem;
using namespace fr9dof;

namespace {

constexpr double kLbf = us::pound_force_N;
constexpr double kFt = us::foot_m;
constexpr double kSlug = kLbf / kFt;

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

nlohmann::ordered_json hopper() {
    return nlohmann::ordered_json::parse(
        read_text(fs::path(FR9DOF_SOURCE_DIR) / "examples" / "hopper.json"));
}

/// The manual's wheel and rail in the config's US units (ft, lb/ft^2).
const nlohmann::ordered_json kKalkerUs = {
    {"from", "kalker"},         {"wheel_load", "static"},          {"factor", 1},
    {"rail_crown_radius", 10.0 / 12}, {"wheel_profile_radius", nullptr},
    {"youngs_modulus", 30e6 * 144},   {"poisson_ratio", 0.25}};

/// The sample with `creep`, speeds 40 and 80 ft/s and `sweep` (its speeds are the config's).
nlohmann::ordered_json config_with(const nlohmann::ordered_json& creep,
                                   const nlohmann::ordered_json& sweep) {
    auto j = hopper();
    j["creep"] = creep;
    j["speeds"] = {40, 80};
    if (!sweep.is_null()) j["sweep"] = sweep;
    return j;
}

io::Study load(const nlohmann::ordered_json& j, const std::string& name = "c.json") {
    return io::load_study_from_string(j.dump(2), name, io::InputKind::json);
}

/// Every located message of a config that must not load (all exit 65).
std::string errors_of(const nlohmann::ordered_json& j) {
    try {
        load(j, "bad.json");
    } catch (const io::IoErrors& e) {
        std::string all;
        for (const auto& x : e.errors()) {
            CHECK(x.code() == io::data_error);
            all += x.located() + "\n";
        }
        return all;
    }
    FAIL("the config loaded");
    return {};
}

std::vector<SweepCaseResult> run_all(const io::Study& s, unsigned threads = 2) {
    std::vector<SweepCaseResult> out;
    SweepOptions o;
    o.threads = threads;
    o.analysis = s.analysis;
    run_sweep(s.vehicle, s.track, s.f_hz, s.sweep->definition, o,
              [&](const SweepCaseResult& r) { out.push_back(r); });
    return out;
}

/// The four numbers of a study as `fr9dof creep --json` prints them, typed into the
/// four-number form of the same config.
io::Study typed_in(const nlohmann::ordered_json& config_with_form) {
    const auto derived = nlohmann::json::parse(io::creep_json(load(config_with_form)));
    auto j = config_with_form;
    j.erase("sweep");
    j["creep"] = {{"f11", derived["f11"]}, {"f12", derived["f12"]}, {"f22", derived["f22"]},
                  {"f33", derived["f33"]}};
    const io::Study s = load(j);
    REQUIRE_FALSE(s.creep_form);
    return s;
}

void check_same_rms(const SweepCaseResult& r, const SpeedResult& run, double rel) {
    REQUIRE(r.error.empty());
    for (std::size_t c = 0; c < r.alignment_rms.size(); ++c) {
        INFO("column " << c);
        CHECK(within_rel(r.alignment_rms[c], run.alignment.rms[c], rel, 0));
        CHECK(within_rel(r.crosslevel_rms[c], run.crosslevel.rms[c], rel, 0));
    }
}

/// Eqs. 9-12 from their printed constants, P in lb, in SI.
CreepCoefficients eqs_9_12(double P_lb) {
    CreepCoefficients c;
    c.lateral = 3552 * std::pow(P_lb, 2.0 / 3) * kLbf;
    c.lateral_spin = 1.1447 * P_lb * kLbf * kFt;
    c.spin = 4.1006e-4 * std::pow(P_lb, 4.0 / 3) * kLbf * kFt * kFt;
    c.longitudinal = 3839 * std::pow(P_lb, 2.0 / 3) * kLbf;
    return c;
}

}  // namespace

TEST_CASE("a sweep over creep/factor gives the RMS of runs with the derived numbers typed in",
          "[creep][sweep]") {
    const std::vector<double> factors = {0.3, 0.65, 1.0};
    const nlohmann::ordered_json sweep = {
        {"parameters", {{{"path", "creep/factor"}, {"values", factors}}}}};
    const io::Study s = load(config_with(kKalkerUs, sweep));
    REQUIRE(s.sweep);
    REQUIRE(s.sweep->definition.creep);
    const auto results = run_all(s);
    REQUIRE(results.size() == 6);  // 3 factors x 2 speeds
    for (const auto& r : results) {
        const double factor = r.axis_values[0];
        INFO("factor " << factor << ", speed " << r.speed);
        nlohmann::ordered_json form = kKalkerUs;
        form["factor"] = factor;
        const io::Study b = typed_in(config_with(form, nullptr));
        check_same_rms(r, analyse_speed(b.vehicle, b.track, r.speed, b.f_hz, b.analysis), 1e-12);
    }
    // The factor really changes the response (F11..F33 are re-derived per case).
    CHECK_FALSE(within_rel(results[0].alignment_rms[0], results[4].alignment_rms[0], 1e-3, 0));
}

TEST_CASE("a sweep over creep/wheel_load derives eqs. 9-12 at each load", "[creep][sweep]") {
    // The manual's form at 50 %, the axis in lb (the config's US units).
    const std::vector<double> loads_lb = {5000, 12500, 30000};
    const nlohmann::ordered_json manual = {{"from", "manual"}, {"wheel_load", "static"}, {"factor", 0.5}};
    const nlohmann::ordered_json sweep = {
        {"parameters", {{{"path", "creep/wheel_load"}, {"values", loads_lb}}}}};
    const io::Study s = load(config_with(manual, sweep));
    const auto& def = s.sweep->definition;
    REQUIRE(def.axes.size() == 1);
    CHECK(within_rel(def.axes[0].values[1], 12500 * kLbf, 1e-15, 0));  // SI inside
    for (std::size_t i = 0; i < loads_lb.size(); ++i) {
        INFO("P = " << loads_lb[i] << " lb");
        const SweepCase c = sweep_case(s.vehicle, s.track, def, i * def.speeds.size());
        const CreepCoefficients e = eqs_9_12(loads_lb[i]);
        CHECK(within_rel(c.vehicle.creep.lateral, 0.5 * e.lateral, 1e-12, 0));
        CHECK(within_rel(c.vehicle.creep.lateral_spin, 0.5 * e.lateral_spin, 1e-12, 0));
        CHECK(within_rel(c.vehicle.creep.spin, 0.5 * e.spin, 1e-12, 0));
        CHECK(within_rel(c.vehicle.creep.longitudinal, 0.5 * e.longitudinal, 1e-12, 0));
    }
    // The cases' RMS values are those of runs at eqs. 9-12 typed in.
    const auto results = run_all(s, 1);
    REQUIRE(results.size() == 6);
    for (const auto& r : results) {
        INFO("P = " << r.axis_values[0] / kLbf << " lb, speed " << r.speed);
        const double P_lb = r.axis_values[0] / kLbf;
        nlohmann::ordered_json form = manual;
        form["wheel_load"] = P_lb;
        const io::Study b = typed_in(config_with(form, nullptr));
        check_same_rms(r, analyse_speed(b.vehicle, b.track, r.speed, b.f_hz, b.analysis), 1e-12);
    }

    // The Kalker form over the same loads: Kalker's theory at each load, within 0.5 % of
    // eqs. 9-12 (docs/model.md section 10: the ratio is 0.996-0.9985 at every load).
    const io::Study k = load(config_with(kKalkerUs, sweep));
    for (std::size_t i = 0; i < loads_lb.size(); ++i) {
        INFO("Kalker, P = " << loads_lb[i] << " lb");
        const SweepCase c = sweep_case(k.vehicle, k.track, k.sweep->definition, i * 2);
        WheelRailContact w = k.creep_form.value().contact;
        const auto direct = kalker_creep(w, loads_lb[i] * kLbf, 1.0);
        CHECK(within_rel(c.vehicle.creep.lateral, direct.creep.lateral, 1e-14, 0));
        CHECK(within_rel(c.vehicle.creep.spin, direct.creep.spin, 1e-14, 0));
        const CreepCoefficients e = eqs_9_12(loads_lb[i]);
        CHECK(within_rel(c.vehicle.creep.lateral, e.lateral, 5e-3, 0));
        CHECK(within_rel(c.vehicle.creep.lateral_spin, e.lateral_spin, 5e-3, 0));
        CHECK(within_rel(c.vehicle.creep.spin, e.spin, 5e-3, 0));
        CHECK(within_rel(c.vehicle.creep.longitudinal, e.longitudinal, 5e-3, 0));
    }
}

TEST_CASE("with a creep form, every case derives F11..F33 from its own car", "[creep][sweep]") {
    // A mass axis changes a static wheel load; creep_scale multiplies the derived values; a
    // rolling-radius axis changes the Kalker contact.
    const nlohmann::ordered_json manual = {{"from", "manual"}, {"wheel_load", "static"}, {"factor", 1}};
    const nlohmann::ordered_json sweep = {
        {"parameters", {{{"path", "car_body/mass"}, {"values", {1000, 2000}}}}},
        {"creep_scale", {0.5, 1.0}}};
    const io::Study s = load(config_with(manual, sweep));
    const auto& def = s.sweep->definition;
    for (std::size_t v = 0; v < 4; ++v) {
        const SweepCase c = sweep_case(s.vehicle, s.track, def, v * def.speeds.size());
        const double mass = c.axis_values[0], scale = c.axis_values[1];
        INFO("car body " << mass / kSlug << " slug, creep_scale " << scale);
        CHECK(within_rel(mass / kSlug, v < 2 ? 1000 : 2000, 1e-12, 0));
        const CreepCoefficients m =
            manual_creep_coefficients(static_wheel_load(c.vehicle, s.analysis.model.gravity), 1.0);
        CHECK(within_rel(c.vehicle.creep.lateral, scale * m.lateral, 1e-15, 0));
        CHECK(within_rel(c.vehicle.creep.spin, scale * m.spin, 1e-15, 0));
    }
    // No axis on the creep inputs: every case is bit for bit the run of the study itself.
    const io::Study plain = load(config_with(kKalkerUs, {{"speeds", {40, 80}}}));
    for (const auto& r : run_all(plain)) {
        const SpeedResult direct =
            analyse_speed(plain.vehicle, plain.track, r.speed, plain.f_hz, plain.analysis);
        check_same_rms(r, direct, 0);
    }
    const io::Study radius = load(config_with(
        kKalkerUs, {{"parameters", {{{"path", "wheelset/rolling_radius"}, {"values", {14.0 / 12, 19.0 / 12}}}}}}));
    const SweepCase small = sweep_case(radius.vehicle, radius.track, radius.sweep->definition, 0);
    WheelRailContact w = radius.creep_form.value().contact;
    w.wheel_rolling_radius = 14.0 / 12 * kFt;
    const double P = static_wheel_load(radius.vehicle, radius.analysis.model.gravity);
    CHECK(within_rel(small.vehicle.creep.lateral, kalker_creep(w, P, 1.0).creep.lateral, 1e-14, 0));
    CHECK_FALSE(within_rel(small.vehicle.creep.lateral, radius.vehicle.creep.lateral, 1e-3, 0));
}

TEST_CASE("axes on creep inputs: located errors where the form does not fit", "[creep][sweep][config]") {
    const nlohmann::ordered_json numbers = hopper()["creep"];
    const nlohmann::ordered_json manual = {{"from", "manual"}, {"wheel_load", 8000}, {"factor", 1}};
    auto axis = [](const char* path, const char* kind, nlohmann::ordered_json v) {
        return nlohmann::ordered_json{{"parameters", {{{"path", path}, {kind, std::move(v)}}}}};
    };
    // An input of a form, but the four numbers.
    CHECK_THAT(errors_of(config_with(numbers, axis("creep/factor", "values", {0.5, 1}))),
               Catch::Contains("bad.json: /sweep/parameters/0: \"creep/factor\" is an input of a "
                               "creep form, but the config's \"creep\" gives the four numbers"));
    // An input of the Kalker form, but the manual's.
    CHECK_THAT(errors_of(config_with(manual, axis("creep/poisson_ratio", "values", {0.25, 0.3}))),
               Catch::Contains("bad.json: /sweep/parameters/0: \"creep/poisson_ratio\" is an "
                               "input of the \"kalker\" creep form only"));
    // The object form points at the axis by its name.
    CHECK_THAT(errors_of(config_with(numbers, {{"parameters", {{"creep/wheel_load", {{"values", {9000}}}}}}})),
               Catch::Contains("bad.json: /sweep/parameters/creep~1wheel_load: \"creep/wheel_load\""));
    // Values on a derived coefficient contradict the form; scaling it is the rule.
    CHECK_THAT(errors_of(config_with(manual, axis("creep/f11", "values", {1e6}))),
               Catch::Contains("bad.json: /sweep/parameters/0: \"creep/f11\" is derived by the "
                               "config's \"manual\" creep form"));
    CHECK_NOTHROW(load(config_with(manual, axis("creep/f11", "scale", {0.5, 1}))));
    CHECK_NOTHROW(load(config_with(numbers, axis("creep/f11", "values", {300000}))));
    // A variant whose form input breaks a rule, in the config's units.
    const std::string e = errors_of(config_with(kKalkerUs, axis("creep/poisson_ratio", "values", {0.25, 0.5})));
    CHECK_THAT(e, Catch::Contains("bad.json: /sweep: creep/poisson_ratio=0.5: creep/poisson_ratio: value 0.5"));
    CHECK_THAT(e, Catch::Contains("must be in [0, 0.5)"));
    CHECK_THAT(errors_of(config_with(manual, axis("creep/wheel_load", "values", {8000, -10}))),
               Catch::Contains("creep/wheel_load=-10 lb: creep/wheel_load: value -10 lb"));
    CHECK_THAT(errors_of(config_with(manual, axis("creep/factor", "scale", {1, 2}))),
               Catch::Contains("creep/factor=2: creep/factor: value 2"));
    CHECK_THAT(errors_of(config_with(kKalkerUs, axis("creep/rail_crown_radius", "values", {0.8, 100}))),
               Catch::Contains("outside Kalker's table"));

    // The library refuses the same without the io layer.
    SweepDefinition def;
    def.speeds = {20};
    def.axes = {value_axis("creep/factor", {0.5})};
    const auto problems = sweep_problems(sample_hopper_car(), TrackSpectra(sample_track()), def);
    REQUIRE(problems.size() == 1);
    CHECK_THAT(problems[0].rule, Catch::Contains("is an input of a creep form"));
    def.creep = CreepForm{};
    def.creep->gravity = ModelOptions{}.gravity;
    CHECK(sweep_problems(sample_hopper_car(), TrackSpectra(sample_track()), def).empty());
    def.axes = {value_axis("creep/youngs_modulus", {2e11})};
    CHECK_THAT(sweep_problems(sample_hopper_car(), TrackSpectra(sample_track()), def).at(0).rule,
               Catch::Contains("Kalker creep form only"));
    def.axes = {value_axis("creep/f22", {20})};
    CHECK_THAT(sweep_problems(sample_hopper_car(), TrackSpectra(sample_track()), def).at(0).rule,
               Catch::Contains("is derived by the creep form"));
}

#ifdef FR9DOF_CLI_PATH
TEST_CASE("fr9dof sweep over creep/wheel_load names the axis with its unit", "[creep][sweep][cli]") {
    fr9dof::test::TempDir dir("fr9dof_creep_sweep");
    auto cfg = config_with(kKalkerUs, {{"parameters", {{{"path", "creep/wheel_load"}, {"values", {6000, 9000}}}}},
                                       {"creep_scale", {0.5, 1}}});
    std::ofstream(dir / "k.json") << cfg.dump(2);
    auto run = [&](const std::string& args) {
        return fr9dof::test::run_command_line(FR9DOF_CLI_PATH, args, dir / "out.txt",
                                              dir / "err.txt");
    };
    REQUIRE(run("sweep '" + (dir / "k.json").string() + "' --threads 2 -o '" + (dir / "out").string() + "'") == 0);
    const std::string csv = read_text(dir / "out" / "summary.csv");
    CHECK_THAT(csv, Catch::StartsWith("case,speed [ft/s],creep/wheel_load [lb],creep_scale [-],"));
    const auto desc = nlohmann::json::parse(read_text(dir / "out" / "sweep.json"));
    CHECK(desc["axes"][0]["name"] == "creep/wheel_load");
    CHECK(desc["axes"][0]["unit"] == "lb");
    CHECK(within_rel(desc["axes"][0]["values"][1].get<double>(), 9000, 1e-14, 0));
    CHECK(desc["cases_total"] == 8);
    // validate names the case count; a bad axis exits 65 with the located message.
    CHECK(run("validate '" + (dir / "k.json").string() + "'") == 0);
    cfg["creep"] = hopper()["creep"];
    std::ofstream(dir / "bad.json") << cfg.dump(2);
    CHECK(run("sweep '" + (dir / "bad.json").string() + "' -o '" + (dir / "bad_out").string() + "'") == 65);
    CHECK_THAT(read_text(dir / "err.txt"),
               Catch::Contains("bad.json: /sweep/parameters/0: \"creep/wheel_load\" is an input of a creep form"));
    CHECK_FALSE(fs::exists(dir / "bad_out"));
}
#endif

TEST_CASE("write_config keeps the creep form, so a sweep over its inputs converts and reloads",
          "[creep][sweep][config]") {
    const io::Study us = load(config_with(
        kKalkerUs, {{"parameters", {{{"path", "creep/wheel_load"}, {"values", {6000, 9000}}}}}}));
    io::Study si_copy = us;
    si_copy.unit_system = UnitSystem::SI;
    const auto text = io::write_config(si_copy);
    const auto j = nlohmann::json::parse(text);
    CHECK(j["creep"]["from"] == "kalker");
    CHECK(j["creep"]["wheel_load"] == "static");
    CHECK(j["creep"]["wheel_profile_radius"].is_null());
    CHECK(within_rel(j["creep"]["rail_crown_radius"].get<double>(), 10 * 0.0254, 1e-15, 0));
    CHECK(within_rel(j["sweep"]["parameters"][0]["values"][1].get<double>(), 9000 * kLbf, 1e-15, 0));
    const io::Study si = io::parse_config(text, "si.json");
    REQUIRE(si.creep_form);
    CHECK(si.vehicle.creep.lateral == us.vehicle.creep.lateral);
    CHECK(si.vehicle.creep.spin == us.vehicle.creep.spin);
    // The SI copy runs the same cases.
    const auto a = run_all(us, 1), b = run_all(si, 1);
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        INFO("case " << i);
        CHECK(within_rel(b[i].alignment_rms[0], a[i].alignment_rms[0], 1e-12, 0));
        CHECK(within_rel(b[i].crosslevel_rms[3], a[i].crosslevel_rms[3], 1e-12, 0));
    }
    // Coefficients changed since the form derived them: the four numbers are written.
    io::Study changed = load(config_with(kKalkerUs, nullptr));
    changed.vehicle.creep.lateral *= 0.9;
    const auto k = nlohmann::json::parse(io::write_config(changed));
    CHECK_FALSE(k["creep"].contains("from"));
    CHECK(within_rel(k["creep"]["f11"].get<double>() * kLbf, changed.vehicle.creep.lateral, 1e-15, 0));
}
