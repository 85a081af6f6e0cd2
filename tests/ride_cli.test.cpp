// The "ride" config object, the `fr9dof ride` command and the ride outputs of `fr9dof run`
// (io/ride.hpp), checked against independent arithmetic on the reported PSDs.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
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

namespace fs = std::filesystem;
using namespace fr9dof;
using fr9dof::test::within_rel;

namespace {

using fr9dof::test::read_text;

const fs::path kExample = fr9dof::test::kSampleJson;

using fr9dof::test::sample_with;

// Sperling's lateral weighting and ISO's Wd written again, independently of lib/ride.cpp.
double b_lateral(double f) {
    const double n = 1.911 * f * f + std::pow(0.25 * f * f, 2);
    const double d = std::pow(1 - 0.277 * f * f, 2) + std::pow(1.563 * f - 0.0368 * f * f * f, 2);
    return 1.25 * 0.588 * std::sqrt(n / d);
}
double wd2(double f) {
    // |H|^2 of each factor in real arithmetic: s = j w.
    const double w = 2 * M_PI * f, w1 = 2 * M_PI * 0.4, w2 = 2 * M_PI * 100, w3 = 2 * M_PI * 2,
                 w4 = w3, q4 = 0.63;
    const double r = w1 / w;  // high pass: 1 / (1 - r^2 - j sqrt2 r)
    const double hh = 1 / (std::pow(1 - r * r, 2) + 2 * r * r);
    const double u = w / w2;
    const double hl = 1 / (std::pow(1 - u * u, 2) + 2 * u * u);
    const double v = w / w4;
    const double ht = (1 + std::pow(w / w3, 2)) / (std::pow(1 - v * v, 2) + std::pow(v / q4, 2));
    return hh * hl * ht;
}
// Trapezoid of wgt(f) G(f) over [lo, hi] with the segment cut at the edges (linear).
template <class W>
double band(const std::vector<double>& f, const std::vector<double>& g, double lo, double hi, W wgt) {
    double s = 0;
    for (std::size_t k = 1; k < f.size(); ++k) {
        const double y0 = wgt(f[k - 1]) * g[k - 1], y1 = wgt(f[k]) * g[k];
        const double a = std::max(f[k - 1], lo), b = std::min(f[k], hi);
        if (b <= a) continue;
        auto at = [&](double x) { return y0 + (y1 - y0) * (x - f[k - 1]) / (f[k] - f[k - 1]); };
        s += 0.5 * (b - a) * (at(a) + at(b));
    }
    return s;
}

}  // namespace

TEST_CASE("ride config: body points in the unit system, coherence validated", "[ride][config]") {
    const io::Study s = io::parse_config(
        sample_with({{"ride",
                      {{"body_points", {{{"name", "cab"}, {"distance_ahead", 10.0}, {"height_above_cg", 1.0}}}},
                       {"coherence", -0.5},
                       {"peak_distance", 5280.0}}}}),
        "ride.json");
    REQUIRE(s.ride.has_value());
    CHECK(s.ride->coherence == -0.5);
    REQUIRE(s.ride->body_points.size() == 1);
    CHECK(within_rel(s.ride->body_points[0].distance_ahead, 3.048, 1e-15, 0.0));
    CHECK(within_rel(s.ride->peak_distance, 5280 * 0.3048, 1e-15, 0.0));
    // Round trip through write_config.
    const io::Study back = io::parse_config(io::write_config(s), "back.json");
    REQUIRE(back.ride.has_value());
    CHECK(within_rel(back.ride->body_points[0].height_above_cg, 0.3048, 1e-12, 0.0));
    CHECK(back.ride->coherence == -0.5);

    // Every broken rule, located.
    try {
        io::parse_config(sample_with({{"ride",
                                       {{"coherence", 1.5},
                                        {"peak_duration_s", -1.0},
                                        {"body_points", {{{"name", "a b"}, {"distance_ahead", 0.0}}}}}}}),
                         "bad.json");
        FAIL("no error");
    } catch (const io::IoErrors& e) {
        std::string all;
        for (const auto& x : e.errors()) all += x.located() + "\n";
        CHECK(all.find("/ride/coherence: value 1.5 must be in [-1, 1]") != std::string::npos);
        CHECK(all.find("/ride/peak_duration_s: value -1 must be > 0") != std::string::npos);
        CHECK(all.find("/ride/body_points/0/height_above_cg: missing") != std::string::npos);
    }
}

#ifdef FR9DOF_CLI_PATH
namespace {
using fr9dof::test::run_cli_line;
}  // namespace

TEST_CASE("fr9dof ride uses the config's tabulated track spectra", "[ride][cli][track_table]") {
    // Tables of 4 x eqs. 15-16 (sampled at 100 points per decade, 1e-4 .. 1e2 rad/m, as in
    // track_table.test.cpp): every acceleration rms doubles against the analytic config,
    // within the interpolation error there (5e-5 on the rms; 1e-4 here). Before the fix
    // `ride` ran eqs. 15-16 whatever the tables said (ratio 1).
    fr9dof::test::TempDir dir("fr9dof_ride_tables");
    const TrackPsdParams tr = sample_track();
    const double ft = 0.3048;
    nlohmann::ordered_json a = {{"spatial_frequency_unit", "rad/ft"}, {"psd_unit", "ft^2/(rad/ft)"},
                                {"sided", "one"}, {"points", nlohmann::ordered_json::array()}};
    nlohmann::ordered_json c = {{"spatial_frequency_unit", "rad/ft"}, {"psd_unit", "rad^2/(rad/ft)"},
                                {"sided", "one"}, {"points", nlohmann::ordered_json::array()}};
    for (int i = 0; i <= 600; ++i) {
        const double om = 1e-4 * std::pow(10.0, i / 100.0);  // [rad/m]
        a["points"].push_back({om * ft, 4 * alignment_spatial_psd(tr, om) / (ft * ft * ft)});
        c["points"].push_back({om * ft, 4 * crosslevel_spatial_psd(tr, om) / ft});
    }
    nlohmann::ordered_json base = nlohmann::ordered_json::parse(read_text(kExample));
    nlohmann::ordered_json track = base["track"];
    track["alignment_table"] = a;
    track["crosslevel_table"] = c;
    std::ofstream(dir.path() / "plain.json") << sample_with({{"ride", nlohmann::ordered_json::object()}});
    std::ofstream(dir.path() / "tables.json")
        << sample_with({{"ride", nlohmann::ordered_json::object()}, {"track", track}});
    for (const char* name : {"plain", "tables"})
        REQUIRE(run_cli_line(std::string("ride '") + (dir.path() / name).string() +
                            ".json' --speed 40 --json",
                        dir.path() / (std::string(name) + ".out"), dir.path() / "err.txt") == 0);
    const auto p = nlohmann::json::parse(read_text(dir.path() / "plain.out"));
    const auto t = nlohmann::json::parse(read_text(dir.path() / "tables.out"));
    REQUIRE(p["runs"][0]["points"].size() == t["runs"][0]["points"].size());
    REQUIRE(p["runs"][0]["points"].size() == 3);
    for (std::size_t k = 0; k < 3; ++k)
        for (const char* in : {"alignment", "crosslevel", "combined"}) {
            INFO(p["runs"][0]["points"][k]["name"] << " " << in);
            const double rp = p["runs"][0]["points"][k][in]["acceleration_rms"].get<double>();
            const double rt = t["runs"][0]["points"][k][in]["acceleration_rms"].get<double>();
            CHECK(within_rel(rt, 2 * rp, 1e-4, 0.0));
        }
}

TEST_CASE("fr9dof ride --json: indices recomputed from the reported PSDs", "[ride][cli]") {
    fr9dof::test::TempDir dir("fr9dof_ride_cli");
    const fs::path cfg = dir.path() / "car.json";
    // A grid covering both bands, two speeds, gamma = 0.5.
    std::ofstream(cfg) << sample_with(
        {{"frequency_grid", {{"kind", "log"}, {"from_hz", 0.2}, {"to_hz", 100.0}, {"points", 400}}},
         {"ride", {{"coherence", 0.5}}}});
    REQUIRE(run_cli_line("ride '" + cfg.string() + "' --speed 40,70 --json", dir.path() / "out.json",
                    dir.path() / "err.txt") == 0);
    const auto j = nlohmann::json::parse(read_text(dir.path() / "out.json"));
    CHECK(j["format"] == "fr9dof-ride");
    CHECK(j["units"]["acceleration_psd"] == "(m/s^2)^2/Hz");
    REQUIRE(j["runs"].size() == 2);
    for (const auto& run : j["runs"]) {
        const auto f = run["f_hz"].get<std::vector<double>>();
        REQUIRE(run["points"].size() == 3);
        for (const auto& p : run["points"])
            for (const char* in : {"alignment", "crosslevel", "combined"}) {
                INFO(p["name"] << " " << in << " at " << run["speed"]);
                const auto& q = p[in];
                const auto g = q["acceleration_psd"].get<std::vector<double>>();
                const double wz = std::pow(
                    2e4 * band(f, g, 0.5, 30.0, [](double x) { return b_lateral(x) * b_lateral(x); }), 0.15);
                CHECK(within_rel(q["sperling_wz"].get<double>(), wz, 5e-3, 0.0));
                CHECK(within_rel(q["iso2631_wd_rms"].get<double>(), std::sqrt(band(f, g, 0.5, 80.0, wd2)),
                                 5e-3, 0.0));
                CHECK(within_rel(q["acceleration_rms"].get<double>(),
                                 std::sqrt(band(f, g, 0.0, 1e9, [](double) { return 1.0; })), 5e-3, 0.0));
                CHECK(q["sperling_band_complete"] == true);
                CHECK(q["iso2631_band_complete"] == true);
            }
    }
    // The table form names every point and input.
    REQUIRE(run_cli_line("ride '" + cfg.string() + "' --speed 40", dir.path() / "out.txt",
                    dir.path() / "err.txt") == 0);
    const std::string text = read_text(dir.path() / "out.txt");
    CHECK(text.find("floor_mid") != std::string::npos);
    CHECK(text.find("combined") != std::string::npos);
    CHECK(text.find("Sperling ride quality") != std::string::npos);
}

TEST_CASE("fr9dof run writes the ride outputs only when the config has a ride object",
          "[ride][cli]") {
    fr9dof::test::TempDir dir("fr9dof_ride_run");
    const fs::path cfg = dir.path() / "car.json";
    std::ofstream(cfg) << sample_with({{"ride", nlohmann::ordered_json::object()}});
    REQUIRE(run_cli_line("run -q '" + cfg.string() + "' -o '" + (dir.path() / "with").string() + "'",
                    dir.path() / "o1", dir.path() / "e1") == 0);
    CHECK(fs::exists(dir.path() / "with" / "ride.json"));
    CHECK(fs::exists(dir.path() / "with" / "ride.csv"));
    CHECK(fs::exists(dir.path() / "with" / "extended_rms.csv"));
    CHECK(fs::exists(dir.path() / "with" / "ride_psd_v40.svg"));
    const std::string report = read_text(dir.path() / "with" / "report.txt");
    CHECK(report.find("RIDE AT BODY POINTS") != std::string::npos);
    CHECK(report.find("EXTENDED RESPONSES") != std::string::npos);
    CHECK(report.find("rear_warp_deflection") != std::string::npos);
    const std::string csv = read_text(dir.path() / "with" / "extended_rms.csv");
    CHECK(csv.find("front_vertical_left_deflection") != std::string::npos);
    CHECK(csv.find("\r\n") != std::string::npos);
    REQUIRE(run_cli_line("run -q '" + kExample.string() + "' -o '" + (dir.path() / "without").string() + "'",
                    dir.path() / "o2", dir.path() / "e2") == 0);
    CHECK_FALSE(fs::exists(dir.path() / "without" / "ride.json"));
}
#endif
