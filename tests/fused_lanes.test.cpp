// The fused lane case (lib/detail/fused_lanes.hpp, certified_solve.hpp solve_fused; issue
// 22): the response quantities, |q|^2 S and the trapezoid rows computed in the kernel's
// SIMD lanes must give, bit for bit, what the unfused path gives: solve_certified into
// TransferPoints, ResponseEvaluator::evaluate of both inputs, |q|^2 S per column and
// TrapezoidAccumulator::add in frequency order. Checked on random cars in both
// formulations, every kernel version the CPU runs (AVX-512, AVX2, SSE2), grids of 1 point,
// of sizes that are not multiples of 8 and past a kernel chunk, with the estimate
// everywhere, with the certified guard, and through the fallback (points that do not
// certify, a singular point that is left out), and with the arrowhead plan.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "../lib/detail/analysis_work.hpp"
#include "../lib/detail/certified_solve.hpp"
#include "../lib/detail/kernel.hpp"
#include "fr9dof/eigen.hpp"
#include "fr9dof/fr9dof.hpp"
#include "support/kernel_models.hpp"

using namespace fr9dof;
using fr9dof::test::same_double;

namespace {

struct Sums {
    detail::PsdSums alignment, crosslevel;
    std::vector<double> rcond;
    std::vector<unsigned char> singular;
};

/// The unfused path, as analyse_speed's band loop computes it.
Sums unfused(const VehicleModel& m, const detail::KernelPlan& plan, const std::vector<double>& f,
             const std::vector<double>& sa, const std::vector<double>& sc) {
    const TransferSolver solver(m);
    const ResponseEvaluator response(m);
    std::vector<TransferPoint> points(f.size());
    detail::solve_certified(solver, f.data(), f.size(), plan, points.data());
    Sums out;
    QuantityVector qa, qc;
    for (std::size_t k = 0; k < f.size(); ++k) {
        const TransferPoint& tp = points[k];
        out.rcond.push_back(tp.rcond);
        out.singular.push_back(tp.singular);
        if (tp.singular) continue;
        response.evaluate(tp.omega, tp.alignment, TrackInput::alignment, qa);
        response.evaluate(tp.omega, tp.crosslevel, TrackInput::crosslevel, qc);
        detail::PsdSums::Row ra, rc;
        for (int q = 0; q < kQuantities; ++q) {  // analysis.cpp's psd_row: |q|^2 s
            ra[q] = (qa(q).real() * qa(q).real() + qa(q).imag() * qa(q).imag()) * sa[k];
            rc[q] = (qc(q).real() * qc(q).real() + qc(q).imag() * qc(q).imag()) * sc[k];
        }
        ra[kTrackInputColumn] = sa[k];
        rc[kTrackInputColumn] = sc[k];
        out.alignment.add(f[k], ra);
        out.crosslevel.add(f[k], rc);
    }
    return out;
}

Sums fused(const VehicleModel& m, const detail::KernelPlan& plan, const std::vector<double>& f,
           const std::vector<double>& sa, const std::vector<double>& sc) {
    detail::FusedPlan fp = detail::plan_fused(m, plan.certify_rcond);
    fp.kernel = plan;
    Sums out;
    out.rcond.assign(f.size(), -1.0);
    out.singular.assign(f.size(), 2);
    detail::solve_fused(TransferSolver(m), fp, f.data(), sa.data(), sc.data(), f.size(),
                        out.rcond.data(), out.singular.data(), out.alignment, out.crosslevel);
    return out;
}

/// Everything bit for bit; returns the number of singular points.
std::size_t require_same(const Sums& a, const Sums& b) {
    REQUIRE(a.rcond.size() == b.rcond.size());
    std::size_t singular = 0;
    for (std::size_t k = 0; k < a.rcond.size(); ++k) {
        INFO("point " << k);
        REQUIRE(same_double(a.rcond[k], b.rcond[k]));
        REQUIRE(a.singular[k] == b.singular[k]);
        singular += a.singular[k];
    }
    REQUIRE(a.alignment.points() == b.alignment.points());
    REQUIRE(a.crosslevel.points() == b.crosslevel.points());
    for (int q = 0; q < kSpectra; ++q) {
        INFO("column " << q);
        REQUIRE(same_double(a.alignment.sums()[q], b.alignment.sums()[q]));
        REQUIRE(same_double(a.crosslevel.sums()[q], b.crosslevel.sums()[q]));
    }
    return singular;
}

/// Track PSDs of the grid: the sample track's, or random positive values.
void spectra(const std::vector<double>& f, double speed, std::mt19937_64* rng,
             std::vector<double>& sa, std::vector<double>& sc) {
    const TrackSpectra track(sample_track());
    std::uniform_real_distribution<double> u(0.1, 10.0);
    sa.resize(f.size());
    sc.resize(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) {
        sa[k] = rng ? u(*rng) : alignment_temporal_psd(track, speed, f[k]);
        sc[k] = rng ? u(*rng) : crosslevel_temporal_psd(track, speed, f[k], 1.28);
    }
}

/// Every kernel version the CPU runs, the best last selected again afterwards.
template <class Fn>
void for_each_version(Fn fn) {
    for (const std::string& v : detail::transfer_kernel_versions()) {
        INFO("kernel " << v);
        REQUIRE(detail::select_transfer_kernel(v));
        fn(v);
    }
    REQUIRE(detail::select_transfer_kernel("auto"));
}

}  // namespace

TEST_CASE("fused lanes: random cars in both formulations match the unfused path bit for bit",
          "[transfer][fused]") {
    const unsigned seed = 2202;
    INFO("seed " << seed);
    std::uniform_real_distribution<double> factor(0.5, 2.0);
    int versions = 0;
    for_each_version([&](const std::string&) {
        ++versions;
        std::mt19937_64 rng(seed);
        int cars = 0;
        for (int trial = 0; trial < 12; ++trial) {
            VehicleParams car = sample_hopper_car();
            for (const auto& field : parameter_fields()) field.ref(car) *= factor(rng);
            const Formulation form = trial % 2 ? Formulation::fr9dof : Formulation::corrected;
            const double v = 2.0 + 30.0 * factor(rng);
            VehicleModel m;
            try {
                m = build_model(car, v, ModelOptions::for_formulation(form));
            } catch (const Error&) {
                continue;  // a combination the rules reject
            }
            ++cars;
            // 301 points: 37 blocks and a tail of 5; 613: past the 256-point kernel chunk.
            const std::vector<double> f =
                trial % 3 == 0 ? log_grid(0.01, 50.0, 613) : log_grid(0.05, 30.0, 301);
            std::vector<double> sa, sc;
            spectra(f, v, trial % 2 ? &rng : nullptr, sa, sc);
            for (double certify : {0.0, kSingularRcond, 1e-10}) {
                INFO("trial " << trial << ", certify " << certify);
                for (bool arrow : {false, true}) {
                    detail::KernelPlan plan;
                    plan.certify_rcond = certify;
                    plan.arrowhead = arrow;
                    const Sums a = fused(m, plan, f, sa, sc), b = unfused(m, plan, f, sa, sc);
                    CHECK(require_same(a, b) == 0);
                    CHECK(a.alignment.points() == f.size());
                    // Real sums: a sum of positive terms, not NaN or zero.
                    CHECK(a.alignment.sums()[kCenterplateForce] > 0);
                    CHECK(std::isfinite(a.crosslevel.sums()[0]));
                }
            }
        }
        CHECK(cars >= 8);
    });
    CHECK(versions >= 1);
}

TEST_CASE("fused lanes: block tails, one point, and the chunk boundary", "[transfer][fused]") {
    const VehicleModel m = build_model(sample_hopper_car(), 12.192, ModelOptions{});
    for_each_version([&](const std::string&) {
        for (std::size_t n : {1, 2, 3, 7, 8, 9, 15, 17, 255, 256, 257, 263}) {
            INFO(n << " points");
            const std::vector<double> f =
                n == 1 ? std::vector<double>{1.7} : log_grid(0.1, 20.0, n);
            std::vector<double> sa, sc;
            spectra(f, 12.192, nullptr, sa, sc);
            detail::KernelPlan plan;
            plan.certify_rcond = 1e-10;
            const Sums a = fused(m, plan, f, sa, sc), b = unfused(m, plan, f, sa, sc);
            require_same(a, b);
            CHECK(a.alignment.points() == n);
            if (n == 1) CHECK(a.alignment.sums()[0] == 0.0);  // one point: no trapezoid yet
        }
    });
}

TEST_CASE("fused lanes: points that do not certify and a singular point take the fallback",
          "[transfer][fused][guard]") {
    // A model whose Z is singular (rank 8) at 2 Hz, on a grid through 2 Hz: that point is
    // flagged and left out of the sums; its neighbours are ill conditioned, so they do not
    // certify and get the estimate.
    std::mt19937_64 rng(2203);
    std::normal_distribution<double> g(0.0, 1.0);
    fr9dof::test::Matrix9c z;
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j) z(i, j) = {g(rng), g(rng)};
    // Rank 8 at 2 Hz only: a complex multiple of a row is no multiple at another w of
    // K + j w C (K = Re z, C = Im z / w_0).
    z.row(8) = std::complex<double>(1.0, 2.0) * z.row(0);
    const VehicleModel m = fr9dof::test::model_with_z(z, 2.0);
    std::vector<double> f = log_grid(1.0, 4.0, 45);
    f[22] = 2.0;  // exactly the singular frequency
    REQUIRE(f[21] < 2.0);
    REQUIRE(f[23] > 2.0);
    std::vector<double> sa, sc;
    spectra(f, 12.192, &rng, sa, sc);
    for_each_version([&](const std::string&) {
        for (double certify : {kSingularRcond, 1e-10, 0.5}) {
            INFO("certify " << certify);
            detail::KernelPlan plan;
            plan.certify_rcond = certify;
            const Sums a = fused(m, plan, f, sa, sc), b = unfused(m, plan, f, sa, sc);
            const TransferPoint est = TransferSolver(m).solve(2.0);
            REQUIRE(est.singular);
            const std::size_t singular = require_same(a, b);
            CHECK(singular == 1);  // 2 Hz alone
            CHECK(a.singular[22] == 1);
            CHECK(a.rcond[22] == est.rcond);  // the singular point reports the estimate
            CHECK(a.alignment.points() == f.size() - 1);
            CHECK(a.alignment.sums()[6] > 0);  // car body lateral
            if (certify == 0.5) {
                // Nothing certifies 0.5: every point's rcond is the estimate.
                const std::vector<TransferPoint> all = TransferSolver(m).solve(f);
                for (std::size_t k = 0; k < f.size(); ++k) CHECK(same_double(a.rcond[k], all[k].rcond));
            }
        }
    });
}

TEST_CASE("fused lanes: a sweep case's analysis is the unfused one bit for bit",
          "[analysis][fused]") {
    // analyse_speed_work without tables, certified guard (a sweep's case), with the fused
    // lane case and without it (SpeedWork::fused): rms, shares, warnings, stability exactly;
    // random cars in both formulations, a grid of 1,001 points (a tail of 1 lane), speeds
    // up to an unstable one; and run's path (tables, outside ranges fused) against the same.
    const unsigned seed = 2204;
    INFO("seed " << seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> factor(0.6, 1.6);
    const TrackSpectra track(sample_track());
    const std::vector<double> f = log_grid(0.1, 20.0, 1001);
    int cases = 0;
    for (int trial = 0; trial < 8; ++trial) {
        VehicleParams car = sample_hopper_car();
        for (const auto& field : parameter_fields()) field.ref(car) *= factor(rng);
        AnalysisOptions opt;
        opt.model = ModelOptions::for_formulation(trial % 2 ? Formulation::fr9dof
                                                            : Formulation::corrected);
        const double v = trial < 6 ? 5.0 + 5.0 * trial : 45.0;
        INFO("trial " << trial << ", V = " << v);
        SpeedResult lean, scalar;
        detail::SpeedWork work;
        work.tables = false;
        work.certify_guard = true;
        try {
            detail::analyse_speed_work(car, track, v, f, opt, lean, work);
        } catch (const Error&) {
            continue;  // a combination the rules reject
        }
        ++cases;
        work.fused = false;
        detail::analyse_speed_work(car, track, v, f, opt, scalar, work);
        fr9dof::test::check_same_rms_warnings_stability(lean, scalar);
        CHECK(std::isfinite(lean.alignment.rms[0]));
        CHECK(lean.alignment.rms[0] > 0);
        // run's analysis (tables) gives the same rms: its band loop is the scalar one.
        const SpeedResult full = analyse_speed(car, track, v, f, opt);
        fr9dof::test::check_same_rms_warnings_stability(lean, full);
    }
    CHECK(cases >= 6);
}
