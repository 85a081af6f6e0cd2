// Tests of include/fr9dof/sweep.hpp: case numbering, validation, determinism whatever the
// thread count and the sharding, agreement with analyse_speed, linearity in the input PSD,
// ordered streaming; and the `fr9dof sweep` command's files with 1, 2 and 4 threads.
#include "fr9dof/sweep.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fr9dof/fr9dof.hpp"
#include "support/approx.hpp"
#include "support/files.hpp"

namespace {

using namespace fr9dof;
using fr9dof::test::within_rel;

/// A small sweep: 3 speeds x front lateral stiffness {0.5, 2} x creep {0.5, 1} = 12 cases,
/// on a coarse FR9DOF grid (10 points per decade, 0.1-20 Hz).
struct Fixture {
    VehicleParams car = sample_hopper_car();
    TrackPsdParams track = sample_track();
    std::vector<double> f = fr9dof_grid(0.1, 10, 20);
    AnalysisOptions analysis;
    SweepDefinition sweep;
    std::optional<ExtendedOptions> ride;  ///< SweepOptions::ride of run()

    Fixture() {
        analysis.check_stability = true;
        sweep.speeds = {12.192, 20.0, 30.0};
        sweep.axes.push_back(scale_axis(front_lateral_stiffness_path(), {0.5, 2.0}));
        sweep.axes.push_back(creep_scale_axis({0.5, 1.0}));
    }

    static std::string front_lateral_stiffness_path() {
        VehicleParams probe{};
        for (const auto& field : parameter_fields())
            if (&field.ref(probe) == &probe.front.lateral_stiffness) return std::string(field.path);
        throw std::logic_error("front lateral stiffness not in parameter_fields()");
    }

    std::vector<SweepCaseResult> run(unsigned threads, std::size_t shard_index = 0,
                                     std::size_t shard_count = 1,
                                     std::size_t max_pending = 0) const {
        SweepOptions options;
        options.ride = ride;
        options.threads = threads;
        options.shard_index = shard_index;
        options.shard_count = shard_count;
        options.max_pending = max_pending;
        options.analysis = analysis;
        std::vector<SweepCaseResult> out;
        run_sweep(car, TrackSpectra(track), f, sweep, options,
                  [&](const SweepCaseResult& r) { out.push_back(r); });
        return out;
    }
};

std::string track_path(double TrackPsdParams::*member) {
    TrackPsdParams probe{};
    for (const auto& field : track_fields())
        if (&field.ref(probe) == &(probe.*member)) return std::string(field.path);
    throw std::logic_error("track field not in track_fields()");
}

/// Bitwise equality of two doubles (NaN equal to the same NaN).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <std::size_t N>
bool same_bits(const std::array<double, N>& a, const std::array<double, N>& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * N) == 0;
}

bool same_bits(const RideIndex& a, const RideIndex& b) {
    return same_bits(a.value, b.value) && same_bits(a.covered_from_hz, b.covered_from_hz) &&
           same_bits(a.covered_to_hz, b.covered_to_hz) && a.band_complete == b.band_complete &&
           a.valid == b.valid;
}

/// The ride values of two cases, bit for bit (the point names and coordinates included).
bool identical_ride(const std::vector<BodyPointRide>& a, const std::vector<BodyPointRide>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t p = 0; p < a.size(); ++p) {
        if (a[p].point.name != b[p].point.name ||
            !same_bits(a[p].point.distance_ahead, b[p].point.distance_ahead) ||
            !same_bits(a[p].point.height_above_cg, b[p].point.height_above_cg) ||
            !same_bits(a[p].acceleration_rms, b[p].acceleration_rms))
            return false;
        for (int i = 0; i < kExtendedInputs; ++i)
            if (!same_bits(a[p].sperling_wz[i], b[p].sperling_wz[i]) ||
                !same_bits(a[p].iso2631_wd_rms[i], b[p].iso2631_wd_rms[i]))
                return false;
    }
    return true;
}

/// Everything a sweep writes about a case, compared bit for bit.
bool identical(const SweepCaseResult& a, const SweepCaseResult& b) {
    if (!identical_ride(a.ride, b.ride)) return false;
    if (a.index != b.index || !same_bits(a.speed, b.speed) || a.value_index != b.value_index ||
        a.axis_values.size() != b.axis_values.size() || a.error != b.error ||
        a.warnings.size() != b.warnings.size())
        return false;
    for (std::size_t k = 0; k < a.axis_values.size(); ++k)
        if (!same_bits(a.axis_values[k], b.axis_values[k])) return false;
    for (std::size_t k = 0; k < a.warnings.size(); ++k)
        if (a.warnings[k].code != b.warnings[k].code ||
            a.warnings[k].message != b.warnings[k].message)
            return false;
    return same_bits(a.alignment_rms, b.alignment_rms) &&
           same_bits(a.crosslevel_rms, b.crosslevel_rms) &&
           same_bits(a.alignment_cutoff_share, b.alignment_cutoff_share) &&
           same_bits(a.crosslevel_cutoff_share, b.crosslevel_cutoff_share) &&
           a.stability.checked == b.stability.checked && a.stability.stable == b.stability.stable &&
           same_bits(a.stability.max_real_part, b.stability.max_real_part);
}

}  // namespace

TEST_CASE("sweep cases are numbered with the speed fastest and the first axis slowest", "[sweep]") {
    const Fixture fx;
    REQUIRE(case_count(fx.sweep) == 12);
    // index = (i_stiffness * 2 + i_creep) * 3 + i_speed
    const SweepCase c = sweep_case(fx.car, TrackSpectra(fx.track), fx.sweep, 7);  // (1*2 + 0)*3 + 1
    CHECK(c.speed == 20.0);
    CHECK(c.value_index == std::vector<std::size_t>{1, 0});
    CHECK(c.axis_values == std::vector<double>{2.0, 0.5});
    CHECK(c.vehicle.front.lateral_stiffness == 2.0 * fx.car.front.lateral_stiffness);
    CHECK(c.vehicle.rear.lateral_stiffness == fx.car.rear.lateral_stiffness);
    CHECK(c.vehicle.creep.lateral == 0.5 * fx.car.creep.lateral);
    CHECK(c.vehicle.creep.lateral_spin == 0.5 * fx.car.creep.lateral_spin);
    CHECK(c.vehicle.creep.spin == 0.5 * fx.car.creep.spin);
    CHECK(c.vehicle.creep.longitudinal == 0.5 * fx.car.creep.longitudinal);
    CHECK_THROWS_AS(sweep_case(fx.car, TrackSpectra(fx.track), fx.sweep, 12), InvalidParameter);

    SweepDefinition plain;
    plain.speeds = {10, 20};
    CHECK(case_count(plain) == 2);
}

TEST_CASE("a value axis sets the field; the creep axis changes the four coefficients only",
          "[sweep]") {
    Fixture fx;
    fx.sweep.axes = {value_axis(Fixture::front_lateral_stiffness_path(), {1.0e6, 3.0e6})};
    const SweepCase c = sweep_case(fx.car, TrackSpectra(fx.track), fx.sweep, 3);  // value 1, speed 0
    CHECK(c.vehicle.front.lateral_stiffness == 3.0e6);
    const SweepAxis creep = creep_scale_axis({0.3});
    CHECK(creep.name == "creep_scale");
    CHECK(creep.paths.size() == 4);
    CHECK(creep.kind == AxisKind::scale);
}

TEST_CASE("sweep_problems reports every broken rule before a case runs", "[sweep]") {
    Fixture fx;
    fx.sweep.speeds = {12.192, -1.0};
    fx.sweep.axes.push_back(scale_axis("no/such/parameter", {1.0}));
    fx.sweep.axes.push_back(creep_scale_axis({}));
    const auto problems = sweep_problems(fx.car, TrackSpectra(fx.track), fx.sweep);
    const auto has = [&](const std::string& text) {
        return std::any_of(problems.begin(), problems.end(), [&](const ParameterProblem& p) {
            return p.field.find(text) != std::string::npos;
        });
    };
    CHECK(has("speeds[1]"));
    CHECK(has("no/such/parameter"));
    CHECK(has("creep_scale"));
    bool ran = false;
    SweepOptions defaults;
    defaults.analysis = fx.analysis;
    CHECK_THROWS_AS(run_sweep(fx.car, TrackSpectra(fx.track), fx.f, fx.sweep, defaults,
                              [&](const SweepCaseResult&) { ran = true; }),
                    InvalidParameter);
    CHECK_FALSE(ran);

    // A variant that breaks a parameter rule is named with its axis value.
    Fixture neg;
    neg.sweep.axes = {scale_axis(Fixture::front_lateral_stiffness_path(), {1.0, -1.0})};
    const auto variant_problems = sweep_problems(neg.car, TrackSpectra(neg.track), neg.sweep);
    REQUIRE_FALSE(variant_problems.empty());
    CHECK(variant_problems.front().field.find("=-1") != std::string::npos);

    SweepOptions bad_shard;
    bad_shard.shard_index = 2;
    bad_shard.shard_count = 2;
    bad_shard.analysis = fx.analysis;
    CHECK_THROWS_AS(
        run_sweep(fx.car, TrackSpectra(fx.track), fx.f, Fixture{}.sweep, bad_shard, nullptr),
        InvalidParameter);
}

TEST_CASE("a sweep gives the same bits with 1, 2 and 4 threads, in case order", "[sweep]") {
    const Fixture fx;
    const auto one = fx.run(1);
    REQUIRE(one.size() == 12);
    for (std::size_t i = 0; i < one.size(); ++i) {
        CHECK(one[i].index == i);
        CHECK(one[i].error.empty());
        CHECK(one[i].stability.checked);
    }
    for (unsigned threads : {2u, 4u}) {
        for (std::size_t pending : {std::size_t(0), std::size_t(1)}) {  // default window, and 1
            INFO("threads " << threads << ", max_pending " << pending);
            const auto many = fx.run(threads, 0, 1, pending);
            REQUIRE(many.size() == one.size());
            for (std::size_t i = 0; i < one.size(); ++i) {
                INFO("case " << i);
                CHECK(identical(one[i], many[i]));
            }
        }
    }
}

TEST_CASE("the shards of a sweep partition it, with the whole sweep's results", "[sweep]") {
    const Fixture fx;
    const auto whole = fx.run(2);
    std::set<std::size_t> seen;
    for (std::size_t shard = 0; shard < 5; ++shard) {  // 5 does not divide 12: uneven shards
        const auto part = fx.run(2, shard, 5);
        for (const auto& r : part) {
            CHECK(r.index % 5 == shard);
            CHECK(seen.insert(r.index).second);  // in no other shard
            REQUIRE(r.index < whole.size());
            CHECK(identical(r, whole[r.index]));
        }
    }
    CHECK(seen.size() == whole.size());
    // More shards than cases: the empty shards run nothing.
    CHECK(fx.run(2, 20, 30).empty());
}

TEST_CASE("a case at creep_scale 1 equals analyse_speed exactly", "[sweep]") {
    Fixture fx;
    fx.sweep.axes = {creep_scale_axis({0.3, 1.0})};
    const auto results = fx.run(2);
    REQUIRE(results.size() == 6);
    for (const auto& r : results) {
        if (r.axis_values[0] != 1.0) continue;
        const SpeedResult direct = analyse_speed(fx.car, TrackSpectra(fx.track), r.speed, fx.f, fx.analysis);
        INFO("speed " << r.speed);
        CHECK(same_bits(r.alignment_rms, direct.alignment.rms));
        CHECK(same_bits(r.crosslevel_rms, direct.crosslevel.rms));
        CHECK(same_bits(r.alignment_cutoff_share, direct.alignment.cutoff_share));
        CHECK(same_bits(r.crosslevel_cutoff_share, direct.crosslevel.cutoff_share));
        REQUIRE(r.warnings.size() == direct.warnings.size());
        for (std::size_t k = 0; k < r.warnings.size(); ++k) {
            CHECK(r.warnings[k].code == direct.warnings[k].code);
            CHECK(r.warnings[k].message == direct.warnings[k].message);
        }
        CHECK(r.stability.stable == direct.stability.stable);
        CHECK(same_bits(r.stability.max_real_part, direct.stability.max_real_part));
    }
    // And creep_scale 0.3 really changes the response.
    CHECK_FALSE(same_bits(results[0].alignment_rms, results[3].alignment_rms));

    // FR9DOF's formulation too (its crosslevel PSD factor, 6.2832, delay sign, ...).
    Fixture lit;
    lit.analysis.model = ModelOptions::for_formulation(Formulation::fr9dof);
    lit.sweep.axes.clear();
    for (const auto& r : lit.run(2)) {
        const SpeedResult direct = analyse_speed(lit.car, TrackSpectra(lit.track), r.speed, lit.f, lit.analysis);
        INFO("fr9dof formulation, speed " << r.speed);
        CHECK(same_bits(r.alignment_rms, direct.alignment.rms));
        CHECK(same_bits(r.crosslevel_rms, direct.crosslevel.rms));
    }
}

/// Ride options of the ride tests: a point ahead and above, one behind and below, and a
/// partial coherence so that the combined input differs from both.
ExtendedOptions ride_fixture_options() {
    ExtendedOptions o;
    o.body_points = {{"cab_end", 9.0, 1.2}, {"b_end_floor", -8.5, -0.9}};
    o.coherence = 0.4;
    return o;
}

TEST_CASE("without SweepOptions::ride a case has no ride values", "[sweep][ride]") {
    const Fixture fx;
    for (const auto& r : fx.run(2)) CHECK(r.ride.empty());
}

TEST_CASE("a sweep's ride values are extended_responses() of each case's parameters",
          "[sweep][ride]") {
    // 3 speeds x front lateral stiffness {0.5, 2} x creep {0.5, 1} = 12 cases, two
    // body points, then the default points.
    for (const bool defaults : {false, true}) {
        Fixture fx;
        fx.ride = defaults ? ExtendedOptions{} : ride_fixture_options();
        fx.ride->coherence = 0.4;
        const auto results = fx.run(2);
        REQUIRE(results.size() == 12);
        for (const auto& r : results) {
            INFO("defaults " << defaults << ", case " << r.index);
            REQUIRE(r.error.empty());
            const SweepCase c = sweep_case(fx.car, TrackSpectra(fx.track), fx.sweep, r.index);
            const SpeedResult direct = analyse_speed(c.vehicle, c.track, c.speed, fx.f, fx.analysis);
            const ExtendedResponses x = extended_responses(direct, *fx.ride);
            REQUIRE(r.ride.size() == x.body_points.size());
            REQUIRE(r.ride.size() == (defaults ? default_body_points(fx.car).size() : 2));
            for (std::size_t p = 0; p < r.ride.size(); ++p) {
                const BodyPointRide& got = r.ride[p];
                const BodyPointRide& want = x.body_points[p];
                INFO("point " << want.point.name);
                CHECK(got.point.name == want.point.name);
                CHECK(got.point.distance_ahead == want.point.distance_ahead);
                for (int i = 0; i < kExtendedInputs; ++i) {
                    INFO("input " << to_string(ExtendedInput(i)));
                    // The same code on the same numbers: 1e-12 relative (in practice equal bits).
                    CHECK(within_rel(got.acceleration_rms[i], want.acceleration_rms[i], 1e-12, 0.0));
                    CHECK(within_rel(got.sperling_wz[i].value, want.sperling_wz[i].value, 1e-12, 0.0));
                    CHECK(within_rel(got.iso2631_wd_rms[i].value, want.iso2631_wd_rms[i].value,
                                     1e-12, 0.0));
                    CHECK(got.sperling_wz[i].band_complete == want.sperling_wz[i].band_complete);
                    CHECK(got.iso2631_wd_rms[i].band_complete ==
                          want.iso2631_wd_rms[i].band_complete);
                    // Real numbers: a freight car's ride at these speeds.
                    CHECK(got.acceleration_rms[i] > 0);
                    CHECK(std::isfinite(got.sperling_wz[i].value));
                    CHECK(got.iso2631_wd_rms[i].value > 0);
                }
                // The grid stops at 20 Hz: Sperling's 30 Hz and ISO's 80 Hz are not reached.
                CHECK_FALSE(got.sperling_wz[0].band_complete);
                CHECK_FALSE(got.iso2631_wd_rms[0].band_complete);
            }
        }
        // The axes change the ride: stiffness 0.5 vs 2 at the same speed and creep.
        CHECK_FALSE(same_bits(results[0].ride[0].acceleration_rms, results[6].ride[0].acceleration_rms));
        // The rest of a case is the sweep's without ride, bit for bit.
        Fixture plain;
        const auto without = plain.run(1);
        for (std::size_t k = 0; k < results.size(); ++k) {
            SweepCaseResult stripped = results[k];
            stripped.ride.clear();
            CHECK(identical(stripped, without[k]));
        }
    }
}

TEST_CASE("a sweep's ride values have the same bits with 1, 2 and 4 threads and any shard",
          "[sweep][ride]") {
    Fixture fx;
    fx.ride = ride_fixture_options();
    const auto one = fx.run(1);
    REQUIRE(one.size() == 12);
    for (const auto& r : one) REQUIRE(r.ride.size() == 2);
    for (unsigned threads : {2u, 4u}) {
        for (std::size_t pending : {std::size_t(0), std::size_t(1)}) {
            INFO("threads " << threads << ", max_pending " << pending);
            const auto many = fx.run(threads, 0, 1, pending);
            REQUIRE(many.size() == one.size());
            for (std::size_t i = 0; i < one.size(); ++i) {
                INFO("case " << i);
                CHECK(identical_ride(one[i].ride, many[i].ride));
                CHECK(identical(one[i], many[i]));
            }
        }
    }
    for (std::size_t shard = 0; shard < 5; ++shard)
        for (const auto& r : fx.run(4, shard, 5)) {
            INFO("shard " << shard << ", case " << r.index);
            CHECK(identical(r, one[r.index]));
        }
}

TEST_CASE("bad ride options stop a sweep before any case runs", "[sweep][ride]") {
    Fixture fx;
    fx.ride = ride_fixture_options();
    fx.ride->coherence = 1.5;
    std::size_t delivered = 0;
    SweepOptions options;
    options.ride = fx.ride;
    options.analysis = fx.analysis;
    try {
        run_sweep(fx.car, TrackSpectra(fx.track), fx.f, fx.sweep, options,
                  [&](const SweepCaseResult&) { ++delivered; });
        FAIL("no exception");
    } catch (const InvalidParameter& e) {
        REQUIRE(e.problems().size() == 1);
        CHECK(e.problems()[0].field == "ride.coherence");
    }
    CHECK(delivered == 0);
}

TEST_CASE("sweep RMS values scale as the square root of the track constants", "[sweep][property]") {
    Fixture fx;
    fx.analysis.check_stability = false;
    fx.sweep.axes = {scale_axis(track_path(&TrackPsdParams::alignment_constant), {1.0, 4.0, 2.5})};
    const auto r = fx.run(2);
    REQUIRE(r.size() == 9);
    for (std::size_t s = 0; s < 3; ++s) {
        const auto& base = r[s];
        for (std::size_t v = 1; v < 3; ++v) {
            const auto& scaled = r[v * 3 + s];
            const double factor = std::sqrt(fx.sweep.axes[0].values[v]);
            for (int q = 0; q < kSpectra; ++q) {
                INFO("speed " << base.speed << ", scale " << fx.sweep.axes[0].values[v]
                              << ", column " << q);
                CHECK(within_rel(scaled.alignment_rms[q], factor * base.alignment_rms[q], 1e-13,
                                 0.0));
                CHECK(same_bits(scaled.crosslevel_rms[q], base.crosslevel_rms[q]));  // untouched
            }
        }
    }
    // The crosslevel constant likewise, on the crosslevel response only.
    fx.sweep.axes = {scale_axis(track_path(&TrackPsdParams::crosslevel_constant), {1.0, 9.0})};
    const auto c = fx.run(1);
    for (std::size_t s = 0; s < 3; ++s)
        for (int q = 0; q < kSpectra; ++q) {
            CHECK(within_rel(c[3 + s].crosslevel_rms[q], 3.0 * c[s].crosslevel_rms[q], 1e-13, 0.0));
            CHECK(same_bits(c[3 + s].alignment_rms[q], c[s].alignment_rms[q]));
        }
}

TEST_CASE("a callback exception stops the sweep and reaches the caller", "[sweep]") {
    const Fixture fx;
    for (unsigned threads : {1u, 2u}) {
        SweepOptions options;
        options.threads = threads;
        options.analysis = fx.analysis;
        std::size_t delivered = 0;
        CHECK_THROWS_WITH(run_sweep(fx.car, TrackSpectra(fx.track), fx.f, fx.sweep, options,
                                    [&](const SweepCaseResult&) {
                                        if (++delivered == 3) throw std::runtime_error("stop here");
                                    }),
                          "stop here");
        CHECK(delivered == 3);
    }
}

// ---------------------------------------------------------------------------------------------
// The CLI: `fr9dof sweep` writes the same files whatever --threads (needs the built CLI and
// the sample config examples/hopper.json).
#ifdef FR9DOF_CLI_PATH
using fr9dof::test::read_text;

TEST_CASE("fr9dof sweep writes identical files with 1, 2 and 4 threads", "[sweep][cli]") {
    namespace fs = std::filesystem;
    const fs::path sample = fs::path(FR9DOF_SOURCE_DIR) / "examples" / "hopper.json";
    if (!fs::exists(sample)) {
        WARN("examples/hopper.json missing: CLI sweep test skipped");
        return;
    }
    const fs::path dir = fs::temp_directory_path() / "fr9dof-sweep-test";
    fs::remove_all(dir);
    fs::create_directories(dir);
    nlohmann::json config;
    {
        std::ifstream in(sample);
        in >> config;
    }
    // Speeds in the config's units: scale factors keep this test unit-agnostic.
    config["sweep"] = {
        {"parameters", {{Fixture::front_lateral_stiffness_path(), {{"scale", {0.5, 1.0}}}}}},
        {"creep_scale", {0.5, 1.0}}};
    const fs::path cfg = dir / "sweep.json";
    std::ofstream(cfg) << config.dump(2);

    auto run = [&](const std::string& args, const fs::path& out) {
        const std::string cmd = std::string("\"") + FR9DOF_CLI_PATH + "\" sweep \"" + cfg.string() +
                                "\" " + args + " -o \"" + out.string() + "\" > \"" +
                                (dir / "stdout.txt").string() + "\" 2>&1";
        const int status = std::system(cmd.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    };
    REQUIRE(run("--threads 1", dir / "t1") == 0);
    REQUIRE(run("--threads 2", dir / "t2") == 0);
    REQUIRE(run("--threads 4", dir / "t4") == 0);
    const std::string cases = read_text(dir / "t1" / "cases.jsonl");
    const std::string summary = read_text(dir / "t1" / "summary.csv");
    REQUIRE_FALSE(cases.empty());
    CHECK(cases == read_text(dir / "t2" / "cases.jsonl"));
    CHECK(cases == read_text(dir / "t4" / "cases.jsonl"));
    CHECK(summary == read_text(dir / "t2" / "summary.csv"));
    CHECK(summary == read_text(dir / "t4" / "summary.csv"));
    CHECK(read_text(dir / "t1" / "sweep.json") == read_text(dir / "t4" / "sweep.json"));
    CHECK_FALSE(fs::exists(dir / "t1" / "cases.jsonl.tmp"));

    // One JSON line per case, in case order, with the declared fields.
    std::istringstream lines(cases);
    std::string line;
    std::size_t n = 0;
    while (std::getline(lines, line)) {
        const auto j = nlohmann::json::parse(line);
        CHECK(j.at("case").get<std::size_t>() == n);
        CHECK(j.at("parameters").contains("creep_scale"));
        CHECK(j.at("rms").at("alignment").contains("car_body_lateral"));
        CHECK(j.contains("stable"));
        ++n;
    }
    const auto meta = nlohmann::json::parse(read_text(dir / "t1" / "sweep.json"));
    CHECK(meta.at("cases_total").get<std::size_t>() == n);

    // Shards 1/2 and 2/2 together hold every line of the whole.
    REQUIRE(run("--shard 1/2", dir / "s1") == 0);
    REQUIRE(run("--shard 2/2", dir / "s2") == 0);
    std::multiset<std::string> whole, parts;
    for (std::istringstream in(cases); std::getline(in, line);) whole.insert(line);
    for (const char* s : {"s1", "s2"})
        for (std::istringstream in(read_text(dir / s / "cases.jsonl")); std::getline(in, line);)
            parts.insert(line);
    CHECK(whole == parts);

    CHECK(run("--shard 3/2", dir / "bad") == 64);  // EX_USAGE
    fs::remove_all(dir);
}

/// Fields of one CSV line (no quoted fields in the lines this test reads), CRLF stripped.
std::vector<std::string> csv_fields(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        out.push_back(line.substr(start, comma - start));
        if (comma == std::string::npos) return out;
        start = comma + 1;
    }
}

TEST_CASE("fr9dof sweep with a ride object: cases.jsonl and summary.csv agree, and the rest is "
          "as without it",
          "[sweep][cli][ride]") {
    namespace fs = std::filesystem;
    const fs::path sample = fs::path(FR9DOF_SOURCE_DIR) / "examples" / "hopper.json";
    if (!fs::exists(sample)) {
        WARN("examples/hopper.json missing: CLI sweep ride test skipped");
        return;
    }
    const fs::path dir = fs::temp_directory_path() / "fr9dof-sweep-ride-test";
    fs::remove_all(dir);
    fs::create_directories(dir / "plain");
    fs::create_directories(dir / "ride");
    nlohmann::json config;
    {
        std::ifstream in(sample);
        in >> config;
    }
    config["sweep"] = {
        {"speeds", {{"from", 30}, {"to", 80}, {"step", 10}}},
        {"parameters", {{Fixture::front_lateral_stiffness_path(), {{"scale", {0.5, 1.0}}}}}},
        {"creep_scale", {0.5, 1.0}}};
    // The same file name in two folders: sweep.json's "config" differs by the folder only.
    std::ofstream(dir / "plain" / "study.json") << config.dump(2);
    config["ride"] = {{"body_points",
                       {{{"name", "cab_end"}, {"distance_ahead", 20.0}, {"height_above_cg", 3.0}},
                        {{"name", "floor_mid"}, {"distance_ahead", 0.0}, {"height_above_cg", -2.99}}}},
                      {"coherence", 0.3}};
    std::ofstream(dir / "ride" / "study.json") << config.dump(2);

    auto run = [&](const fs::path& cfg, const std::string& args, const fs::path& out) {
        const std::string cmd = std::string("\"") + FR9DOF_CLI_PATH + "\" sweep \"" + cfg.string() +
                                "\" " + args + " -o \"" + out.string() + "\" > \"" +
                                (dir / "stdout.txt").string() + "\" 2>&1";
        const int status = std::system(cmd.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    };
    REQUIRE(run(dir / "plain" / "study.json", "--threads 2", dir / "plain-out") == 0);
    for (const char* t : {"1", "2", "4"})
        REQUIRE(run(dir / "ride" / "study.json", std::string("--threads ") + t,
                    dir / (std::string("ride-t") + t)) == 0);
    const fs::path out = dir / "ride-t1";
    const std::string cases = read_text(out / "cases.jsonl");
    const std::string summary = read_text(out / "summary.csv");
    // (c) Every thread count writes the same bytes.
    for (const char* t : {"ride-t2", "ride-t4"}) {
        INFO(t);
        CHECK(cases == read_text(dir / t / "cases.jsonl"));
        CHECK(summary == read_text(dir / t / "summary.csv"));
        CHECK(read_text(out / "sweep.json") == read_text(dir / t / "sweep.json"));
    }

    // (b) summary.csv's ride columns are cases.jsonl's values to 10 significant digits.
    std::vector<std::string> rows;
    for (std::istringstream in(summary); std::getline(in, rows.emplace_back());) {}
    rows.pop_back();  // the empty string after the last line
    const auto header = csv_fields(rows.at(0));
    std::vector<nlohmann::json> lines;
    {
        std::istringstream in(cases);
        for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
    }
    REQUIRE(lines.size() == 24);  // 6 speeds x 2 stiffnesses x 2 creep scales
    REQUIRE(rows.size() == lines.size() + 1);
    std::size_t compared = 0;
    for (std::size_t k = 0; k < lines.size(); ++k) {
        const auto fields = csv_fields(rows[k + 1]);
        REQUIRE(fields.size() == header.size());
        const auto& ride = lines[k].at("ride");
        REQUIRE(ride.size() == 2);
        CHECK(ride[0].at("name") == "cab_end");
        for (const auto& point : ride)
            for (const char* input : {"alignment", "crosslevel", "combined"}) {
                const auto& v = point.at(input);
                const std::string stem = point.at("name").get<std::string>() + "/" + input + "/";
                auto column = [&](const std::string& name) {
                    const auto it = std::find(header.begin(), header.end(), stem + name);
                    REQUIRE(it != header.end());
                    return fields[std::size_t(it - header.begin())];
                };
                for (const auto& [key, col] :
                     {std::pair{"acceleration_rms", "acceleration_rms [m/s^2]"},
                      {"sperling_wz", "sperling_wz [-]"},
                      {"iso2631_wd_rms", "iso2631_wd_rms [m/s^2]"}}) {
                    INFO("case " << k << " " << stem << key);
                    const double json_value = v.at(key).get<double>();
                    CHECK(json_value > 0);
                    CHECK(within_rel(std::stod(column(col)), json_value, 1e-9, 0.0));
                    ++compared;
                }
                CHECK(column("sperling_band_complete") ==
                      (v.at("sperling_band_complete").get<bool>() ? "true" : "false"));
                CHECK(column("iso2631_band_complete") ==
                      (v.at("iso2631_band_complete").get<bool>() ? "true" : "false"));
            }
    }
    CHECK(compared == 24 * 2 * 3 * 3);
    // The ride columns come last.
    CHECK(header.back() == "floor_mid/combined/iso2631_band_complete");

    // The rest of the files is byte for byte the sweep without "ride".
    const std::string plain_summary = read_text(dir / "plain-out" / "summary.csv");
    std::vector<std::string> plain_rows;
    for (std::istringstream in(plain_summary); std::getline(in, plain_rows.emplace_back());) {}
    plain_rows.pop_back();
    REQUIRE(plain_rows.size() == rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
        INFO("summary.csv line " << k);
        std::string plain = plain_rows[k];
        REQUIRE(plain.back() == '\r');
        plain.pop_back();
        CHECK(rows[k].compare(0, plain.size(), plain) == 0);
        CHECK(rows[k][plain.size()] == ',');
    }
    {
        std::istringstream in(read_text(dir / "plain-out" / "cases.jsonl"));
        std::size_t k = 0;
        for (std::string line; std::getline(in, line); ++k) {
            REQUIRE(k < lines.size());
            auto with = lines[k];
            with.erase("ride");
            CHECK(nlohmann::json::parse(line) == with);
            CHECK(line.find("\"ride\"") == std::string::npos);
        }
        CHECK(k == lines.size());
    }
    auto meta = nlohmann::json::parse(read_text(out / "sweep.json"));
    auto plain_meta = nlohmann::json::parse(read_text(dir / "plain-out" / "sweep.json"));
    CHECK_FALSE(plain_meta.contains("ride"));
    const auto& points = meta.at("ride").at("points");
    REQUIRE(points.size() == 2);
    CHECK(points[0].at("distance_ahead").get<double>() == 20.0);  // config units
    CHECK(points[1].at("height_above_cg").get<double>() == -2.99);
    CHECK(meta.at("ride").at("coherence").get<double>() == 0.3);
    meta.erase("ride");
    meta.erase("config");
    plain_meta.erase("config");
    CHECK(meta == plain_meta);
    fs::remove_all(dir);
}
#endif
