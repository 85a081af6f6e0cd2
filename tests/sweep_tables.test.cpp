// Sweeps over tabulated track spectra (include/fr9dof/sweep.hpp "Tabulated track spectra",
// docs/batch.md, docs/config.md "Tabulated spectra"): each case equals analyse_speed on the
// same TrackSpectra with the case's parameters; a dense table of eqs. 15-16 sweeps like the
// constants within the interpolation error; axes on replaced constants and sweep speeds
// outside a table are refused before anything runs (library: InvalidParameter; config and
// CLI: located, exit 65); sweep.json and summary.csv say where the spectra came from.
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

#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/config.hpp"
#include "fr9dof/io/error.hpp"
#include "fr9dof/io/sweep_output.hpp"
#include "fr9dof/io/track.hpp"
#include "support/approx.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fr9dof;
using fr9dof::test::read_text;
using fr9dof::test::within_rel;
using fr9dof::test::write_text;

const fs::path kExamples = fs::path(FR9DOF_SOURCE_DIR) / "examples";

std::string front_lateral_stiffness_path() {
    VehicleParams probe{};
    for (const auto& field : parameter_fields())
        if (&field.ref(probe) == &probe.front.lateral_stiffness) return std::string(field.path);
    FAIL("front lateral stiffness not in parameter_fields()");
    return {};
}

/// A measured-looking alignment spectrum: eq. (15) of the sample track with a bump of +60 %
/// around 0.5 rad/m (wavelength 12.6 m), 400 points from 1e-4 to 1e2 rad/m.
PsdTable bumpy_alignment_table() {
    const TrackPsdParams tr = sample_track();
    PsdTable t = sample_table(&alignment_spatial_psd, tr, 1e-4, 1e2, 400);
    for (std::size_t i = 0; i < t.omega.size(); ++i) {
        const double x = std::log(t.omega[i] / 0.5);
        t.psd[i] *= 1.0 + 0.6 * std::exp(-x * x / 0.2);
    }
    return t;
}

std::vector<SweepCaseResult> run(const TrackSpectra& track, const std::vector<double>& f,
                                 const AnalysisOptions& analysis, const SweepDefinition& sweep,
                                 unsigned threads) {
    SweepOptions options;
    options.threads = threads;
    options.analysis = analysis;
    std::vector<SweepCaseResult> out;
    run_sweep(sample_hopper_car(), track, f, sweep, options,
              [&](const SweepCaseResult& r) { out.push_back(r); });
    return out;
}

bool has_problem(const std::vector<ParameterProblem>& problems, const std::string& field,
                 const std::string& rule_part) {
    for (const auto& p : problems)
        if (p.field == field && p.rule.find(rule_part) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST_CASE("a sweep over a tabulated track gives, case by case, analyse_speed on that track",
          "[sweep][track_table]") {
    // Alignment from a table (eq. 15 with a bump), crosslevel from eq. 16 whose constants
    // the axes change: APHI scaled, OMGC set (it enters eq. 16 too, so it stays sweepable),
    // and the car: front lateral stiffness and creep. 3 speeds x 2 x 2 x 2 x 2 = 48 cases.
    TrackSpectra base(sample_track());
    base.alignment = bumpy_alignment_table();
    const std::vector<double> f = fr9dof_grid(0.1, 20, 20);
    AnalysisOptions analysis;
    SweepDefinition sweep;
    sweep.speeds = {12.192, 20.0, 30.0};
    sweep.axes = {scale_axis(front_lateral_stiffness_path(), {0.5, 2.0}),
                  scale_axis("track/crosslevel_constant", {1.0, 4.0}),
                  value_axis("track/rolloff_frequency", {0.6, 1.2}),
                  creep_scale_axis({0.5, 1.0})};
    REQUIRE(sweep_problems(sample_hopper_car(), base, sweep).empty());
    const auto results = run(base, f, analysis, sweep, 2);
    REQUIRE(results.size() == 48);
    const VehicleParams car0 = sample_hopper_car();
    for (const auto& r : results) {
        // The case's parameters, built here by hand (not by sweep_case).
        VehicleParams car = car0;
        car.front.lateral_stiffness *= r.axis_values[0];
        for (double* c : {&car.creep.lateral, &car.creep.lateral_spin, &car.creep.spin,
                          &car.creep.longitudinal})
            *c *= r.axis_values[3];
        TrackSpectra track = base;
        track.constants.crosslevel_constant *= r.axis_values[1];
        track.constants.rolloff_frequency = r.axis_values[2];
        const SpeedResult direct = analyse_speed(car, track, r.speed, f, analysis);
        INFO("case " << r.index);
        REQUIRE(r.error.empty());
        for (int q = 0; q < kSpectra; ++q) {
            INFO("column " << q);
            CHECK(within_rel(r.alignment_rms[q], direct.alignment.rms[q], 1e-12, 0.0));
            CHECK(within_rel(r.crosslevel_rms[q], direct.crosslevel.rms[q], 1e-12, 0.0));
        }
        CHECK(r.stability.stable == direct.stability.stable);
        // sweep_case gives the same spectra: the base table, the case's constants.
        const SweepCase c = sweep_case(car0, base, sweep, r.index);
        REQUIRE(c.track.alignment);
        CHECK(c.track.alignment->psd == base.alignment->psd);
        CHECK_FALSE(c.track.crosslevel);
        CHECK(c.track.constants.rolloff_frequency == r.axis_values[2]);
    }
    // The table is what the alignment response sees: OMGC and APHI change the crosslevel
    // response only. Case index = (((i_k 2 + i_a) 2 + i_o) 2 + i_c) 3 + i_speed.
    for (std::size_t s = 0; s < 3; ++s) {
        const auto& a = results[s];                 // APHI x1, OMGC 0.6, creep 0.5
        const auto& b = results[(1 * 2 + 1) * 6 + s];  // APHI x4, OMGC 1.2, creep 0.5
        for (int q = 0; q < kSpectra; ++q) {
            CHECK(a.alignment_rms[q] == b.alignment_rms[q]);
            CHECK(a.crosslevel_rms[q] != b.crosslevel_rms[q]);
        }
    }
    // And the table differs from eq. 15: the same case on the constants differs.
    const auto analytic = run(TrackSpectra(sample_track()), f, analysis, sweep, 1);
    CHECK_FALSE(within_rel(analytic[0].alignment_rms[6], results[0].alignment_rms[6], 1e-3, 0.0));
    CHECK(analytic[0].crosslevel_rms[6] == results[0].crosslevel_rms[6]);
}

TEST_CASE("a sweep over tables sampled densely from eqs. 15-16 agrees with the sweep on the "
          "constants",
          "[sweep][track_table]") {
    // Tolerance as tests/track_table.test.cpp (docs/model.md section 14): 100 points per
    // decade from 1e-4 to 1e2 rad/m err by up to 2.6e-5 in S between nodes, always low;
    // rms^2 = integral |H|^2 S, so an rms errs by at most half S's relative error whatever
    // the car: 5e-5 (measured there 3e-5). The speeds 12.192-30 m/s need 0.021-10.3 rad/m.
    const TrackPsdParams constants = sample_track();
    TrackSpectra tab(constants);
    tab.alignment = sample_table(&alignment_spatial_psd, constants, 1e-4, 1e2, 601);
    tab.crosslevel = sample_table(&crosslevel_spatial_psd, constants, 1e-4, 1e2, 601);
    const std::vector<double> f = fr9dof_grid(0.1, 40, 20);
    SweepDefinition sweep;
    sweep.speeds = {12.192, 20.0, 30.0};
    sweep.axes = {scale_axis(front_lateral_stiffness_path(), {0.5, 2.0}),
                  creep_scale_axis({0.3, 1.0})};
    for (const Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
        AnalysisOptions analysis;
        analysis.model = ModelOptions::for_formulation(form);
        const auto on_tables = run(tab, f, analysis, sweep, 2);
        const auto on_constants = run(constants, f, analysis, sweep, 2);
        REQUIRE(on_tables.size() == 12);
        REQUIRE(on_constants.size() == 12);
        double worst = 0;
        for (std::size_t k = 0; k < on_tables.size(); ++k)
            for (int q = 0; q < kSpectra; ++q) {
                INFO("formulation " << int(form) << ", case " << k << ", column " << q);
                CHECK(within_rel(on_tables[k].alignment_rms[q], on_constants[k].alignment_rms[q],
                                 5e-5, 0.0));
                CHECK(within_rel(on_tables[k].crosslevel_rms[q],
                                 on_constants[k].crosslevel_rms[q], 5e-5, 0.0));
                worst = std::max({worst,
                                  std::abs(on_tables[k].alignment_rms[q] /
                                               on_constants[k].alignment_rms[q] - 1),
                                  std::abs(on_tables[k].crosslevel_rms[q] /
                                               on_constants[k].crosslevel_rms[q] - 1)});
            }
        CHECK(worst > 0);  // the tables are not the constants
    }
}

TEST_CASE("sweep_problems: an axis on a constant the tables replace; run_sweep: a speed "
          "outside a table",
          "[sweep][track_table]") {
    const VehicleParams car = sample_hopper_car();
    TrackSpectra align_only(sample_track());
    align_only.alignment = bumpy_alignment_table();
    SweepDefinition sweep;
    sweep.speeds = {20.0};
    sweep.axes = {scale_axis("track/alignment_constant", {1.0, 2.0})};
    auto problems = sweep_problems(car, align_only, sweep);
    CHECK(has_problem(problems, "track/alignment_constant: track/alignment_constant",
                      "enters only the spectra that track/alignment_table replace"));
    // OMGC also enters eq. 16: sweepable while crosslevel has no table; APHI, OMGS too.
    for (const char* path : {"track/rolloff_frequency", "track/crosslevel_constant",
                             "track/crosslevel_rolloff_frequency"}) {
        sweep.axes = {scale_axis(path, {1.0, 2.0})};
        INFO(path);
        CHECK(sweep_problems(car, align_only, sweep).empty());
    }
    // Both tabulated: every track constant is replaced; a named axis names itself.
    TrackSpectra both = align_only;
    both.crosslevel = sample_table(&crosslevel_spatial_psd, sample_track(), 1e-4, 1e2, 50);
    sweep.axes = {scale_axis("track/rolloff_frequency", {2.0})};
    sweep.axes[0].name = "omgc";
    CHECK(has_problem(sweep_problems(car, both, sweep), "omgc: track/rolloff_frequency",
                      "track/alignment_table and track/crosslevel_table replace"));
    sweep.axes = {scale_axis("track/crosslevel_rolloff_frequency", {2.0})};
    CHECK(has_problem(sweep_problems(car, both, sweep),
                      "track/crosslevel_rolloff_frequency: track/crosslevel_rolloff_frequency",
                      "track/crosslevel_table replace"));
    // The same axes on eqs. 15-16 are fine.
    CHECK(sweep_problems(car, TrackSpectra(sample_track()), sweep).empty());
    // A bad table is reported once, not per variant.
    TrackSpectra bad = align_only;
    bad.alignment->psd[3] = -1.0;
    sweep.axes = {creep_scale_axis({0.5, 0.7, 1.0})};
    problems = sweep_problems(car, bad, sweep);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].field == "track/alignment_table[3].psd");

    // run_sweep refuses a speed whose band leaves the table (error tails), before any case:
    // the table ends at 1e2 rad/m, and 2 pi 20 Hz / 1 m/s = 125.7 rad/m.
    sweep.speeds = {20.0, 1.0};
    bool ran = false;
    try {
        run_sweep(car, align_only, fr9dof_grid(0.1, 10, 20), sweep, SweepOptions{},
                  [&](const SweepCaseResult&) { ran = true; });
        FAIL("no exception");
    } catch (const InvalidParameter& e) {
        REQUIRE(e.problems().size() == 1);
        CHECK(e.problems()[0].field == "speeds[1]");
        CHECK(e.problems()[0].value == 1.0);
        CHECK_THAT(e.problems()[0].rule, Catch::Contains("outside track/alignment_table"));
    }
    CHECK_FALSE(ran);
    // With a power-law tail above, it runs.
    align_only.alignment->above = {TableTail::Kind::power_law, -2.0};
    CHECK(run(align_only, fr9dof_grid(0.1, 10, 20), AnalysisOptions{}, sweep, 1).size() == 6);
}

// ---------------------------------------------------------------------------------------------
// Configs and the CLI.
namespace {

/// examples/hopper.json with an inline alignment table (eq. 15 with the bump, rad/ft) and a
/// crosslevel table in `cl.csv` (eq. 16, rad/m), and `sweep`; written to dir/name.
fs::path table_config(const fs::path& dir, const std::string& name, const nlohmann::json& sweep) {
    auto j = nlohmann::json::parse(read_text(kExamples / "hopper.json"));
    j.erase("$schema");
    const double ft = 0.3048;
    const PsdTable a = bumpy_alignment_table();
    nlohmann::json pts = nlohmann::json::array();
    for (std::size_t i = 0; i < a.omega.size(); ++i)
        pts.push_back({a.omega[i] * ft, a.psd[i] / (ft * ft * ft)});
    j["track"]["alignment_table"] = {{"spatial_frequency_unit", "rad/ft"},
                                     {"psd_unit", "ft^2/(rad/ft)"},
                                     {"sided", "one"},
                                     {"points", pts}};
    const PsdTable c = sample_table(&crosslevel_spatial_psd, sample_track(), 1e-4, 1e2, 300);
    std::ostringstream csv;
    csv.precision(17);
    csv << "spatial_frequency [rad/m],crosslevel_psd [rad^2/(rad/m)]\n";
    for (std::size_t i = 0; i < c.omega.size(); ++i) csv << c.omega[i] << "," << c.psd[i] << "\n";
    write_text(dir / "cl.csv", csv.str());
    j["track"]["crosslevel_table"] = {{"file", "cl.csv"}, {"sided", "one"}};
    j["sweep"] = sweep;
    write_text(dir / name, j.dump(1));
    return dir / name;
}

std::string load_error(const fs::path& config) {
    try {
        (void)io::load_study(config);
    } catch (const io::IoErrors& e) {
        std::string all;
        for (const auto& x : e.errors()) all += x.located() + "\n";
        return all;
    } catch (const io::IoError& e) {
        return e.located();
    }
    return "no error";
}

}  // namespace

TEST_CASE("a config with tables and a sweep loads; bad axes and uncovered speeds are located",
          "[io][sweep][track_table]") {
    test::TempDir tmp("fr9dof_sweep_tables");
    // Was refused ("a sweep over a track given by tables is not supported").
    const fs::path good = table_config(
        tmp.path(), "good.json",
        {{"speeds", {30, 60, 90}},
         {"parameters", {{"front_suspension/lateral_stiffness", {{"scale", {0.5, 1}}}}}},
         {"creep_scale", {0.5, 1}}});
    const io::Study s = io::load_study(good);
    REQUIRE(s.sweep);
    CHECK(case_count(s.sweep->definition) == 12);
    CHECK(s.alignment_table_file.empty());
    CHECK(s.crosslevel_table_file == "cl.csv");

    // An axis on a replaced constant: at the axis' pointer, naming the axis and the table.
    // Both inputs are tabulated, so OMGC is replaced too.
    for (const char* path : {"track/alignment_constant", "track/rolloff_frequency",
                             "track/crosslevel_rolloff_frequency"}) {
        INFO(path);
        const fs::path bad = table_config(tmp.path(), "bad_axis.json",
                                          {{"parameters", {{path, {{"scale", {1, 2}}}}}}});
        const std::string pointer = std::string(path).replace(5, 1, "~1");
        CHECK_THAT(load_error(bad), Catch::Contains("bad_axis.json: /sweep/parameters/" +
                                                    pointer + ": \"" + path +
                                                    "\" enters only the spectra that"));
    }
    const fs::path named = table_config(
        tmp.path(), "named.json",
        {{"parameters", nlohmann::json::array({{{"name", "ax"},
                                                 {"paths", nlohmann::json::array(
                                                               {"track/alignment_constant"})},
                                                 {"scale", {1, 2}}}})}});
    CHECK_THAT(load_error(named),
               Catch::Contains("named.json: /sweep/parameters/0/paths/0: axis \"ax\": "
                               "\"track/alignment_constant\" enters only the spectra that "
                               "/track/alignment_table replaces"));

    // A sweep speed outside a table: at the speed's pointer, naming the table. The tables
    // end at 1e2 rad/m (30.48 rad/ft); the grid's last frequency 20.5 Hz at 2 ft/s needs
    // 2 pi 20.5 / 2 = 64.5 rad/ft.
    const fs::path slow = table_config(tmp.path(), "slow.json", {{"speeds", {30, 2, 60}}});
    const std::string e = load_error(slow);
    CHECK_THAT(e, Catch::Contains("slow.json: /sweep/speeds/1: sweep speed 2 ft/s needs the "
                                  "spectrum of /track/alignment_table at 64.5"));
    CHECK_THAT(e, Catch::Contains("but the table covers 3.048e-05 .. 30.48 rad/ft"));
    CHECK_THAT(e, Catch::Contains("slow.json: /sweep/speeds/1: sweep speed 2 ft/s needs the "
                                  "spectrum of /track/crosslevel_table"));
    CHECK_THAT(e, Catch::Contains("\"above\" rule is \"error\" (1 of the 3 sweep speeds)"));
    const fs::path range = table_config(tmp.path(), "range.json",
                                        {{"speeds", {{"from", 1}, {"to", 61}, {"count", 3}}}});
    CHECK_THAT(load_error(range),
               Catch::Contains("range.json: /sweep/speeds: sweep speed 1 ft/s needs the spectrum"));
}

#ifdef FR9DOF_CLI_PATH
namespace {

int run_cli(const std::string& args, const fs::path& log) {
    return fr9dof::test::run_command_line(FR9DOF_CLI_PATH, args, log);
}

}  // namespace

TEST_CASE("fr9dof sweep on a tabulated track: the rms of analyse_speed per case, the sources "
          "in sweep.json and summary.csv; bad inputs exit 65",
          "[sweep][track_table][cli]") {
    test::TempDir tmp("fr9dof_sweep_tables_cli");
    const fs::path cfg = table_config(
        tmp.path(), "tab.json",
        {{"speeds", {30, 60, 90}},
         {"parameters", {{"front_suspension/lateral_stiffness", {{"scale", {0.5, 1}}}}}},
         {"creep_scale", {0.5, 1}}});
    REQUIRE(run_cli("validate '" + cfg.string() + "'", tmp / "v.log") == 0);
    CHECK_THAT(read_text(tmp / "v.log"), Catch::Contains("sweep of 12 cases"));
    REQUIRE(run_cli("sweep '" + cfg.string() + "' --threads 2 -o '" + (tmp / "out").string() + "'",
                    tmp / "s.log") == 0);

    // Case by case, the rms of analyse_speed on the config's spectra with the case's car,
    // as cases.jsonl writes them (US units, shortest round-trip text): 1e-12.
    const io::Study s = io::load_study(cfg);
    const TrackSpectra spectra = s.track;
    std::istringstream lines(read_text(tmp / "out" / "cases.jsonl"));
    std::string line;
    std::size_t n = 0;
    const double ft = 0.3048;
    while (std::getline(lines, line)) {
        const auto j = nlohmann::json::parse(line);
        const SweepCase c = sweep_case(s.vehicle, spectra, s.sweep->definition, n);
        VehicleParams car = s.vehicle;
        car.front.lateral_stiffness *= c.axis_values[0];
        for (double* x : {&car.creep.lateral, &car.creep.lateral_spin, &car.creep.spin,
                          &car.creep.longitudinal})
            *x *= c.axis_values[1];
        const SpeedResult direct = analyse_speed(car, spectra, c.speed, s.f_hz, s.analysis);
        INFO("case " << n);
        CHECK(j.at("parameters").at("creep_scale").get<double>() == c.axis_values[1]);
        for (const char* q : {"car_body_lateral", "front_truck_lateral", "track_input"}) {
            const int col = std::string(q) == "track_input"
                                ? kTrackInputColumn
                                : (std::string(q) == "car_body_lateral" ? 6 : 0);
            INFO(q);
            CHECK(within_rel(j.at("rms").at("alignment").at(q).get<double>() * ft,
                             direct.alignment.rms[col], 1e-12, 0.0));
            CHECK(within_rel(j.at("rms").at("crosslevel").at(q).get<double>() *
                                 (col == kTrackInputColumn ? 1.0 : ft),
                             direct.crosslevel.rms[col], 1e-12, 0.0));
        }
        ++n;
    }
    CHECK(n == 12);

    // Where the spectra came from.
    const auto meta = nlohmann::json::parse(read_text(tmp / "out" / "sweep.json"));
    CHECK(meta.at("track").at("alignment").at("spectrum") == "table");
    CHECK(meta.at("track").at("alignment").at("source") == "inline");
    CHECK(meta.at("track").at("alignment").at("points") == 400);
    CHECK(meta.at("track").at("alignment").at("spatial_frequency_unit") == "rad/ft");
    CHECK(meta.at("track").at("crosslevel").at("source") == "cl.csv");
    CHECK(meta.at("track").at("crosslevel").at("above") == "error");
    const std::string summary = read_text(tmp / "out" / "summary.csv");
    CHECK_THAT(summary, Catch::StartsWith("case,speed [ft/s],front_suspension/lateral_stiffness "
                                          "[-],creep_scale [-],alignment_spectrum,"
                                          "crosslevel_spectrum,stable,"));
    CHECK_THAT(summary, Catch::Contains("\r\n0,30,0.5,0.5,table:inline,table:cl.csv,"));

    // Bad inputs: 65, located, nothing written.
    const fs::path axis = table_config(
        tmp.path(), "axis.json", {{"parameters", {{"track/crosslevel_constant", {{"scale", {1, 2}}}}}}});
    CHECK(run_cli("sweep '" + axis.string() + "' -o '" + (tmp / "axis_out").string() + "'",
                  tmp / "a.log") == 65);
    CHECK_THAT(read_text(tmp / "a.log"),
               Catch::Contains("axis.json: /sweep/parameters/track~1crosslevel_constant: "
                               "\"track/crosslevel_constant\" enters only the spectra that "
                               "/track/crosslevel_table replaces"));
    CHECK_FALSE(fs::exists(tmp / "axis_out"));
    CHECK(run_cli("validate '" + axis.string() + "'", tmp / "av.log") == 65);
    const fs::path slow = table_config(tmp.path(), "slow.json", {{"speeds", {30, 2}}});
    CHECK(run_cli("sweep '" + slow.string() + "' -o '" + (tmp / "slow_out").string() + "'",
                  tmp / "sl.log") == 65);
    CHECK_THAT(read_text(tmp / "sl.log"),
               Catch::Contains("slow.json: /sweep/speeds/1: sweep speed 2 ft/s needs the "
                               "spectrum of /track/alignment_table"));
    CHECK_FALSE(fs::exists(tmp / "slow_out"));
}
#endif
