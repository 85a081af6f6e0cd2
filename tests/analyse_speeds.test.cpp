// analyse_speeds on several threads (include/fr9dof/analysis.hpp) against the sequential
// overload: the same bits for every speed, in list order, whatever the thread count, and
// the same exception (the first failing speed in list order).
#include <catch2/catch.hpp>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "fr9dof/fr9dof.hpp"

namespace {

using namespace fr9dof;

/// Bitwise equality of two results' numbers (NaN equal to NaN).
bool same_bits(double a, double b) { return a == b || (a != a && b != b); }

void check_same(const SpeedResult& a, const SpeedResult& b) {
    REQUIRE(a.speed == b.speed);
    REQUIRE(a.f_hz == b.f_hz);
    CHECK(a.stability.checked == b.stability.checked);
    CHECK(a.stability.stable == b.stability.stable);
    CHECK(same_bits(a.stability.max_real_part, b.stability.max_real_part));
    for (const auto* pair : {&a.alignment, &a.crosslevel}) {
        const InputResponse& x = *pair;
        const InputResponse& y = pair == &a.alignment ? b.alignment : b.crosslevel;
        for (int c = 0; c < kSpectra; ++c) CHECK(same_bits(x.rms[c], y.rms[c]));
        REQUIRE(x.psd.rows() == y.psd.rows());
        long differ = 0;
        for (Index i = 0; i < x.psd.rows(); ++i) {
            for (int c = 0; c < kSpectra; ++c) differ += !same_bits(x.psd(i, c), y.psd(i, c));
            for (int q = 0; q < kQuantities; ++q)
                differ += !(same_bits(x.transfer(i, q).real(), y.transfer(i, q).real()) &&
                            same_bits(x.transfer(i, q).imag(), y.transfer(i, q).imag()));
        }
        CHECK(differ == 0);
    }
    CHECK(a.warnings.size() == b.warnings.size());
}

}  // namespace

TEST_CASE("analyse_speeds on threads gives the sequential results bit for bit, in order",
          "[analysis][threads]") {
    const VehicleParams car = sample_hopper_car();
    const TrackPsdParams track = sample_track();
    const std::vector<double> f = fr9dof_grid(0.1, 20, 20);
    std::vector<double> speeds;  // 10 .. 130 ft/s: stable and unstable speeds (87.8 ft/s)
    for (int k = 1; k <= 13; ++k) speeds.push_back(k * 10 * 0.3048);
    const AnalysisOptions options;
    const auto sequential = analyse_speeds(car, TrackSpectra(track), speeds, f, options);
    for (unsigned threads : {1u, 2u, 3u, 8u, 0u}) {
        INFO("threads " << threads);
        const auto parallel = analyse_speeds(car, TrackSpectra(track), speeds, f, options, threads);
        REQUIRE(parallel.size() == speeds.size());
        for (std::size_t k = 0; k < speeds.size(); ++k) check_same(parallel[k], sequential[k]);
    }
    CHECK(analyse_speeds(car, TrackSpectra(track), {}, f, options, 4).empty());
}

TEST_CASE("analyse_speeds on threads throws the error of the first failing speed in list order",
          "[analysis][threads]") {
    const VehicleParams car = sample_hopper_car();
    const TrackPsdParams track = sample_track();
    const std::vector<double> f = fr9dof_grid(0.1, 10, 20);
    std::vector<double> speeds(12, 12.192);
    speeds[5] = -1.0;                                      // the first bad speed
    speeds[9] = std::numeric_limits<double>::quiet_NaN();  // a later one, another message
    auto message = [&](unsigned threads) {
        try {
            if (threads == 1000)
                (void)analyse_speeds(car, TrackSpectra(track), speeds, f, AnalysisOptions{});
            else
                (void)analyse_speeds(car, TrackSpectra(track), speeds, f, AnalysisOptions{}, threads);
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    const std::string expected = message(1000);  // the sequential overload
    REQUIRE(expected != "no exception");
    for (unsigned threads : {1u, 2u, 4u, 12u}) {
        INFO("threads " << threads);
        CHECK(message(threads) == expected);
    }
}
