// The files of `fr9dof simulate` from the I/O library (io/time_history.hpp): header, units,
// decimation and values of time_history.csv against the arrays given, and the rms and
// batch-means standard error of simulate_rms.csv against values worked out by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "fr9dof/error.hpp"
#include "fr9dof/io/time_history.hpp"
#include "fr9dof/io/track.hpp"
#include "support/approx.hpp"

using namespace fr9dof;
using fr9dof::test::within_rel;

namespace {

constexpr double kFt = 0.3048;             // [m]
constexpr double kLbf = 4.4482216152605;   // [N]

// The records of a CRLF text, each split at commas (no quoted fields in these files).
std::vector<std::vector<std::string>> records(const std::string& text) {
    std::vector<std::vector<std::string>> out;
    std::size_t a = 0;
    for (std::size_t b; (b = text.find("\r\n", a)) != std::string::npos; a = b + 2) {
        std::vector<std::string> f;
        std::stringstream line(text.substr(a, b - a));
        for (std::string cell; std::getline(line, cell, ',');) f.push_back(cell);
        out.push_back(f);
    }
    CHECK(a == text.size());  // every record ends in CRLF, nothing after the last
    return out;
}

// 300 samples at 0.01 s: quantity 0 (front_truck_lateral) = 0.1 k m, quantity kAxleForce0
// = 1000 + k N, car_body_roll (an angle) = 1e-3 sin(2 pi k / 20) rad, and
// centerplate_lateral_force = (b + 1) N in batch b of the 200 samples at t >= 1 s.
struct History {
    std::vector<double> t, alignment, crosslevel;
    Table<double, kQuantities> q{300};
};
History history() {
    History h;
    for (int k = 0; k < 300; ++k) {
        h.t.push_back(0.01 * k);
        h.alignment.push_back(0.002 * k);  // [m]
        h.crosslevel.push_back(-1e-4 * k);  // [rad]
        for (int c = 0; c < kQuantities; ++c) h.q(k, c) = 0.0;
        h.q(k, 0) = 0.1 * k;
        h.q(k, kAxleForce0) = 1000.0 + k;
        h.q(k, kDofs - 1) = 1e-3 * std::sin(2 * M_PI * k / 20.0);
        h.q(k, kCenterplateForce) = k < 100 ? 50.0 : double((k - 100) / 20 + 1);
    }
    return h;
}

}  // namespace

TEST_CASE("render_time_history_csv: header, units and every n-th row of the arrays given",
          "[io][time_history]") {
    const History h = history();
    const std::string csv = io::render_time_history_csv(h.t, h.q, h.alignment, h.crosslevel,
                                                        UnitSystem::US, 7);
    const auto r = records(csv);
    REQUIRE(r.size() == 1 + 43);  // header, samples 0, 7, ..., 294
    REQUIRE(r[0].size() == 1 + kQuantities + 2);
    CHECK(r[0][0] == "time [s]");
    CHECK(r[0][1] == "front_truck_lateral [ft]");
    CHECK(r[0][2] == "front_truck_yaw [rad]");
    CHECK(r[0][1 + kDofs - 1] == "car_body_roll [rad]");
    CHECK(r[0][1 + kAxleForce0] == "axle_1_lateral_force [lb]");
    CHECK(r[0][16] == "alignment_axle_1 [ft]");
    CHECK(r[0][17] == "crosslevel_axle_1 [rad]");
    // Record 4 is sample 21: values converted by the factors of the unit system, written
    // with the 10 significant digits of every CSV file (5e-10 rel).
    const auto& row = r[4];
    REQUIRE(row.size() == 18);
    CHECK(within_rel(std::stod(row[0]), 0.21, 5e-10, 0.0));
    CHECK(within_rel(std::stod(row[1]), 0.1 * 21 / kFt, 5e-10, 0.0));
    CHECK(within_rel(std::stod(row[1 + kAxleForce0]), 1021.0 / kLbf, 5e-10, 0.0));
    CHECK(within_rel(std::stod(row[kDofs]), 1e-3 * std::sin(2 * M_PI * 21 / 20.0), 5e-10, 0.0));
    CHECK(within_rel(std::stod(row[16]), 0.002 * 21 / kFt, 5e-10, 0.0));
    CHECK(within_rel(std::stod(row[17]), -1e-4 * 21, 5e-10, 0.0));
    CHECK(row[2] == "0");
    // SI: the values as given, every sample.
    const auto si = records(io::render_time_history_csv(h.t, h.q, h.alignment, h.crosslevel,
                                                        UnitSystem::SI));
    REQUIRE(si.size() == 301);
    CHECK(si[0][1] == "front_truck_lateral [m]");
    CHECK(si[0][1 + kAxleForce0] == "axle_1_lateral_force [N]");
    CHECK(si[0][16] == "alignment_axle_1 [m]");
    CHECK(within_rel(std::stod(si[300][1]), 29.9, 5e-10, 0.0));
    CHECK(within_rel(std::stod(si[300][16]), 0.598, 5e-10, 0.0));
    // Arrays of different lengths are refused.
    std::vector<double> short_track(h.alignment.begin(), h.alignment.end() - 1);
    CHECK_THROWS_AS(io::render_time_history_csv(h.t, h.q, short_track, h.crosslevel, UnitSystem::SI),
                    InvalidParameter);
}

TEST_CASE("time_history_rms and render_simulate_rms_csv: rms after the transient and the "
          "batch-means standard error, against hand-worked values",
          "[io][time_history]") {
    const History h = history();
    const io::TimeHistoryRms s = io::time_history_rms(h.t, h.q, 1.0 - 1e-9, 10);
    CHECK(s.first_sample == 100);
    CHECK(s.samples == 200);
    // centerplate_lateral_force: batch b holds 20 samples of b + 1 [N]: rms sqrt(38.5), batch
    // rms 1..10 (mean 5.5), SE = sqrt(sum (b + 1 - 5.5)^2 / 9 / 10) = sqrt(82.5 / 90).
    CHECK(within_rel(s.rms[kCenterplateForce], std::sqrt(38.5), 1e-14, 0.0));
    CHECK(within_rel(s.standard_error[kCenterplateForce], std::sqrt(82.5 / 90), 1e-14, 0.0));
    // car_body_roll: whole periods in every batch: rms 1e-3 / sqrt(2), SE 0 (to roundoff).
    CHECK(within_rel(s.rms[kDofs - 1], 1e-3 / std::sqrt(2.0), 1e-13, 0.0));
    CHECK(s.standard_error[kDofs - 1] < 1e-15);
    // front_truck_lateral = 0.1 k m, k = 100..299: rms^2 = 0.01 mean(k^2).
    double k2 = 0;
    for (int k = 100; k < 300; ++k) k2 += double(k) * k / 200;
    CHECK(within_rel(s.rms[0], 0.1 * std::sqrt(k2), 1e-14, 0.0));

    const auto r = records(io::render_simulate_rms_csv(s, UnitSystem::US));
    REQUIRE(r.size() == 1 + kQuantities);
    CHECK(r[0] == std::vector<std::string>{"quantity", "rms", "rms_standard_error", "unit"});
    const auto& cp = r[1 + kCenterplateForce];
    REQUIRE(cp.size() == 4);
    CHECK(cp[0] == "centerplate_lateral_force");
    CHECK(cp[3] == "lb");
    CHECK(within_rel(std::stod(cp[1]), std::sqrt(38.5) / kLbf, 5e-10, 0.0));
    CHECK(within_rel(std::stod(cp[2]), std::sqrt(82.5 / 90) / kLbf, 5e-10, 0.0));
    CHECK(r[1][3] == "ft");
    CHECK(within_rel(std::stod(r[1][1]), 0.1 * std::sqrt(k2) / kFt, 5e-10, 0.0));
    CHECK(r[kDofs][3] == "rad");

    // Too few samples after the transient for 10 batches of 10.
    CHECK_THROWS_AS(io::time_history_rms(h.t, h.q, 2.5, 10), InvalidParameter);
}

TEST_CASE("render_time_history_svg: the start-up transient shaded and left out of the scale",
          "[io][time_domain]") {
    // A record of 1000 samples over 10 s: within +-1 except a spike of 1e4 at t = 0.05 s,
    // inside a 2 s transient. With the transient given, the y ticks span about +-1 (the
    // spike runs off the edge); without it, the spike sets the scale (ticks to 10000).
    std::vector<double> t(1000), y(1000);
    for (std::size_t k = 0; k < t.size(); ++k) {
        t[k] = 0.01 * double(k);
        y[k] = std::sin(2 * M_PI * t[k]);
    }
    y[5] = 1e4;
    const std::vector<fr9dof::io::TimePanel> panels{{"Lateral centerplate force", "[lb]", y}};
    const std::string with = fr9dof::io::render_time_history_svg("T", "S", "c", t, panels, 2.0);
    const std::string without = fr9dof::io::render_time_history_svg("T", "S", "c", t, panels);
    CHECK(with.find(">start-up transient</text>") != std::string::npos);
    CHECK(without.find("start-up transient") == std::string::npos);
    CHECK(with.find(">1.0</text>") != std::string::npos);    // a tick at 1 (step 0.5)
    CHECK(with.find(">10000</text>") == std::string::npos);  // no tick near the spike
    CHECK(without.find(">10000</text>") != std::string::npos);
    CHECK(with.find(">\u22121.0</text>") != std::string::npos);  // a real minus sign
}
