// Interleaved lane groups (issue 22, docs/performance.md "Interleaved lane groups"): the
// kernel on GCC vector types of twice the register width (two blocks of frequencies per
// instruction) must give every lane exactly the bits of the register-wide kernel: nothing
// crosses lanes but the any() skips, and vsincos's libm fallback (|x| > 1e5 rad) stays per
// register group. Checked on every kernel version the CPU runs, interleaved against not,
// bit for bit (the bit patterns, so -0 against +0 would fail too): TransferSolver::solve and
// the fused lane case on random cars in both formulations, with the estimate and the
// certified guard, dense and arrowhead LU, grids with tails of 1 to 263 points (not
// multiples of 16), grids whose high frequencies take the libm fallback in some groups
// only, and a singular point.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "../lib/detail/certified_solve.hpp"
#include "../lib/detail/kernel.hpp"
#include "../lib/detail/lane_lu.hpp"
#include "fr9dof/fr9dof.hpp"
#include "support/kernel_models.hpp"

using namespace fr9dof;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Run {
    std::vector<TransferPoint> points;  // TransferSolver's path (solve_certified)
    detail::PsdSums alignment, crosslevel;  // the fused lane case
    std::vector<double> rcond;
    std::vector<unsigned char> singular;
};

Run run(const VehicleModel& m, const detail::KernelPlan& plan, const std::vector<double>& f,
        int interleave) {
    detail::select_kernel_interleave(interleave);
    const TransferSolver solver(m);
    Run r;
    r.points.resize(f.size());
    detail::solve_certified(solver, f.data(), f.size(), plan, r.points.data());
    std::vector<double> sa(f.size()), sc(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) {
        sa[k] = 1.0 / (1.0 + f[k]);
        sc[k] = 2.0 / (3.0 + f[k] * f[k]);
    }
    detail::FusedPlan fp = detail::plan_fused(m, plan.certify_rcond);
    fp.kernel = plan;
    r.rcond.assign(f.size(), -1.0);
    r.singular.assign(f.size(), 2);
    detail::solve_fused(solver, fp, f.data(), sa.data(), sc.data(), f.size(), r.rcond.data(),
                        r.singular.data(), r.alignment, r.crosslevel);
    detail::select_kernel_interleave(-1);
    return r;
}

/// Interleaved against not, every number bit for bit; returns the singular points.
int require_same(const Run& a, const Run& b) {
    REQUIRE(a.points.size() == b.points.size());
    int singular = 0;
    for (std::size_t k = 0; k < a.points.size(); ++k) {
        INFO("point " << k << " at " << a.points[k].f_hz << " Hz");
        const TransferPoint &p = a.points[k], &q = b.points[k];
        REQUIRE(same_bits(p.rcond, q.rcond));
        REQUIRE(p.singular == q.singular);
        for (int i = 0; i < 9; ++i) {
            REQUIRE(same_bits(p.alignment(i).real(), q.alignment(i).real()));
            REQUIRE(same_bits(p.alignment(i).imag(), q.alignment(i).imag()));
            REQUIRE(same_bits(p.crosslevel(i).real(), q.crosslevel(i).real()));
            REQUIRE(same_bits(p.crosslevel(i).imag(), q.crosslevel(i).imag()));
        }
        REQUIRE(same_bits(a.rcond[k], b.rcond[k]));
        REQUIRE(a.singular[k] == b.singular[k]);
        REQUIRE(same_bits(a.rcond[k], p.rcond));  // the fused case's rcond is the solver's
        singular += p.singular;
    }
    REQUIRE(a.alignment.points() == b.alignment.points());
    for (int q = 0; q < kSpectra; ++q) {
        INFO("column " << q);
        REQUIRE(same_bits(a.alignment.sums()[q], b.alignment.sums()[q]));
        REQUIRE(same_bits(a.crosslevel.sums()[q], b.crosslevel.sums()[q]));
    }
    return singular;
}

template <class Fn>
void for_each_version(Fn fn) {
    int versions = 0;
    for (const std::string& v : detail::transfer_kernel_versions()) {
        INFO("kernel " << v);
        REQUIRE(detail::select_transfer_kernel(v));
        ++versions;
        fn();
    }
    REQUIRE(detail::select_transfer_kernel("auto"));
    CHECK(versions >= 1);
}

}  // namespace

TEST_CASE("interleaved lanes: vsincos on 16 lanes is vsincos on each group of 8",
          "[transfer][kernel][interleave]") {
    using K16 = detail::Lanes<16>;
    using K8 = detail::Lanes<8>;
    std::mt19937_64 rng(2204);
    std::uniform_real_distribution<double> small(-50.0, 50.0), big(1e5, 1e7);
    int fallbacks = 0, mixed = 0;
    for (int trial = 0; trial < 200; ++trial) {
        K16::V x;
        bool bad[2] = {false, false};
        for (int l = 0; l < 16; ++l) {
            const bool out = (trial % 3 == 1 && l == trial % 16) || (trial % 7 == 2 && l < 8);
            x[l] = out ? big(rng) : small(rng);
            if (trial == 5 && l == 9) x[l] = std::numeric_limits<double>::quiet_NaN();
            bad[l / 8] = bad[l / 8] || !(std::fabs(x[l]) <= detail::kSinCosFastLimit);
        }
        fallbacks += bad[0] || bad[1];
        mixed += bad[0] != bad[1];
        K16::V s, c;
        K16::vsincos<8>(x, s, c);
        for (int g = 0; g < 2; ++g) {
            K8::V xg, sg, cg;
            for (int l = 0; l < 8; ++l) xg[l] = x[8 * g + l];
            K8::vsincos(xg, sg, cg);
            for (int l = 0; l < 8; ++l) {
                INFO("trial " << trial << ", lane " << 8 * g + l << ", x = " << x[8 * g + l]);
                REQUIRE(same_bits(s[8 * g + l], sg[l]));
                REQUIRE(same_bits(c[8 * g + l], cg[l]));
                if (bad[g]) {  // the fallback group: libm itself
                    REQUIRE(same_bits(s[8 * g + l], std::sin(x[8 * g + l])));
                    REQUIRE(same_bits(c[8 * g + l], std::cos(x[8 * g + l])));
                }
            }
        }
    }
    CHECK(fallbacks > 50);
    CHECK(mixed > 50);  // one group through libm, the other through the polynomial
}

TEST_CASE("interleaved lanes: random cars, every version, bit for bit", "[transfer][interleave]") {
    const unsigned seed = 2205;
    INFO("seed " << seed);
    std::uniform_real_distribution<double> factor(0.5, 2.0);
    for_each_version([&] {
        std::mt19937_64 rng(seed);
        int cars = 0;
        for (int trial = 0; trial < 6; ++trial) {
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
            const std::vector<double> f = log_grid(0.01, 50.0, trial % 2 ? 301 : 613);
            for (double certify : {0.0, 1e-10})
                for (bool arrow : {false, true}) {
                    INFO("trial " << trial << ", certify " << certify << ", arrow " << arrow);
                    detail::KernelPlan plan;
                    plan.certify_rcond = certify;
                    plan.arrowhead = arrow;
                    CHECK(require_same(run(m, plan, f, 1), run(m, plan, f, 0)) == 0);
                }
        }
        CHECK(cars >= 4);
    });
}

TEST_CASE("interleaved lanes: tails of 1 to 263 points and the libm fallback in some groups",
          "[transfer][interleave]") {
    const VehicleModel m = build_model(sample_hopper_car(), 12.192, ModelOptions{});
    for_each_version([&] {
        for (std::size_t n : {1, 2, 3, 5, 7, 8, 9, 12, 15, 16, 17, 23, 31, 33, 255, 256, 257, 263}) {
            // Up to 3e5 Hz: w l / V passes 1e5 rad in the last points, so some register
            // groups take libm while their interleaved partner does not.
            for (double top : {20.0, 3e5}) {
                INFO(n << " points up to " << top << " Hz");
                const std::vector<double> f =
                    n == 1 ? std::vector<double>{top} : log_grid(0.1, top, n);
                for (bool arrow : {false, true}) {
                    detail::KernelPlan plan;
                    plan.certify_rcond = 1e-10;
                    plan.arrowhead = arrow;
                    const Run a = run(m, plan, f, 1), b = run(m, plan, f, 0);
                    require_same(a, b);
                    CHECK(a.alignment.points() == n);
                }
            }
        }
    });
}

TEST_CASE("interleaved lanes: a singular point is flagged the same", "[transfer][interleave]") {
    std::mt19937_64 rng(2206);
    std::normal_distribution<double> g(0.0, 1.0);
    fr9dof::test::Matrix9c z;
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j) z(i, j) = {g(rng), g(rng)};
    z.row(8) = std::complex<double>(1.0, 2.0) * z.row(0);  // rank 8 at 2 Hz
    const VehicleModel m = fr9dof::test::model_with_z(z, 2.0);
    std::vector<double> f = log_grid(1.0, 4.0, 37);
    f[18] = 2.0;  // exactly the singular frequency (4^(18/36) but for rounding)
    REQUIRE(f[17] < 2.0);
    REQUIRE(f[19] > 2.0);
    for_each_version([&] {
        for (double certify : {0.0, 1e-10, 0.5}) {
            INFO("certify " << certify);
            detail::KernelPlan plan;
            plan.certify_rcond = certify;
            const Run a = run(m, plan, f, 1);
            CHECK(require_same(a, run(m, plan, f, 0)) == 1);
            CHECK(a.singular[18] == 1);
        }
    });
}
