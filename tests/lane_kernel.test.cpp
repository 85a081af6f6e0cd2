// The SIMD-lane transfer kernel (lib/detail/lane_lu.hpp through TransferSolver) against an
// independent reference: Eigen's complex LU for the solutions, and the exact reciprocal
// condition number 1 / (||Z||_1 ||Z^-1||_1) from Eigen's full-pivoting inverse for the
// estimate. Matrices: the sample car over speeds and frequencies, random complex matrices
// (every pivot order), matrices with zero diagonals, badly scaled ones, singular ones and
// NaN; blocks mixing good and singular lanes.
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "../lib/detail/lane_lu.hpp"  // the kernel internals: vsincos
#include "../lib/detail/kernel.hpp"  // the test switches of the kernel versions
#include "fr9dof/eigen.hpp"
#include "fr9dof/fr9dof.hpp"
#include "support/kernel_models.hpp"
#include "support/models.hpp"

using namespace fr9dof;
using cd = std::complex<double>;
using fr9dof::test::Matrix9c;
using fr9dof::test::exact_rcond;
using fr9dof::test::model_with_z;
using fr9dof::test::z_of;
using detail::select_transfer_kernel;
using detail::transfer_kernel_versions;

namespace {

double rel_err(const Vector9c& a, const Vector9c& e) {
    return (as_eigen(a) - as_eigen(e)).norm() / as_eigen(e).norm();
}

struct Worst {
    double x = 0;          ///< largest relative error of a solution vs Eigen's LU
    double over = 0;       ///< largest estimate / exact rcond
    double under = 1e300;  ///< smallest estimate / exact rcond
    int points = 0;
};

/// Checks one point of the kernel against the reference; updates the worst figures.
void compare(const VehicleModel& m, const TransferPoint& p, Worst& worst) {
    const Matrix9c z = z_of(m, p.omega);
    const Eigen::PartialPivLU<Matrix9c> lu(z);
    const Vector9c xa = to_fixed(lu.solve(as_eigen(input_vector(m, TrackInput::alignment, p.omega))));
    const Vector9c xc = to_fixed(lu.solve(as_eigen(input_vector(m, TrackInput::crosslevel, p.omega))));
    const double rc = exact_rcond(z);
    REQUIRE_FALSE(p.singular);
    worst.x = std::max({worst.x, rel_err(p.alignment, xa), rel_err(p.crosslevel, xc)});
    worst.over = std::max(worst.over, p.rcond / rc);
    worst.under = std::min(worst.under, p.rcond / rc);
    ++worst.points;
}

}  // namespace

TEST_CASE("lane kernel: the sample car in both formulations matches Eigen's LU",
          "[transfer][kernel]") {
    Worst worst;
    for (Formulation formulation : {Formulation::fr9dof, Formulation::corrected}) {
        for (double v : {2.0, 12.192, 26.0, 40.0}) {  // [m/s], 40 is above the critical speed
            const VehicleModel m =
                build_model(sample_hopper_car(), v, ModelOptions::for_formulation(formulation));
            const TransferSolver s(m);
            const std::vector<double> f = log_grid(0.01, 200.0, 301);  // 37 blocks + 5
            for (const TransferPoint& p : s.solve(f)) compare(m, p, worst);
        }
    }
    INFO("points " << worst.points << ", max rel. error " << worst.x
                   << ", rcond estimate / exact in [" << worst.under << ", " << worst.over << "]");
    CHECK(worst.points == 2 * 4 * 301);
    CHECK(worst.x < 1e-12);
    // Hager's estimate of ||Z^-1||_1 is a lower bound: rcond is over-estimated, never under
    // (to rounding), and by a small factor in practice (Higham: rarely more than 3).
    CHECK(worst.under > 1 - 1e-9);
    CHECK(worst.over < 3.0);
}

TEST_CASE("lane kernel: random complex matrices, every pivot order", "[transfer][kernel]") {
    std::mt19937_64 rng(20261213);
    std::normal_distribution<double> g(0.0, 1.0);
    Worst worst;
    const double f = 1.7;
    for (int trial = 0; trial < 400; ++trial) {
        Matrix9c z;
        for (int i = 0; i < 9; ++i)
            for (int j = 0; j < 9; ++j) z(i, j) = {g(rng), g(rng)};
        if (trial % 4 == 1) z.diagonal().setZero();    // every step must pivot
        if (trial % 4 == 2) z.row(trial % 9) *= 1e-8;  // badly scaled rows
        if (trial % 4 == 3) z *= std::pow(10.0, double(trial % 40) * 7 - 140);  // 1e-140..1e133
        const VehicleModel m = model_with_z(z, f);
        const TransferPoint p = TransferSolver(m).solve(f);
        compare(m, p, worst);
    }
    INFO("max rel. error " << worst.x << ", rcond estimate / exact in [" << worst.under << ", "
                           << worst.over << "]");
    CHECK(worst.x < 1e-9);  // random matrices: rcond down to ~1e-4, errors ~ eps / rcond
    CHECK(worst.under > 1 - 1e-9);
    CHECK(worst.over < 10.0);
}

TEST_CASE("lane kernel: singular lanes are flagged and leave their neighbours alone",
          "[transfer][kernel][singular]") {
    // Nine uncoupled oscillators; Z(f0) has an exactly zero first column at w0^2 = k_1.
    const double f0 = 1.25;
    const VehicleModel m = test::singular_oscillators(f0);
    const TransferSolver s(m);
    // A block: singular lane 3, good lanes around it.
    std::vector<double> f = {0.3, 0.5, 0.9, f0, 1.6, 2.0, 2.5, 3.0, 3.5};
    const std::vector<TransferPoint> block = s.solve(f);
    for (std::size_t k = 0; k < f.size(); ++k) {
        const TransferPoint one = s.solve(f[k]);
        INFO("f = " << f[k]);
        CHECK(block[k].singular == (k == 3));
        CHECK(block[k].rcond == one.rcond);  // bit for bit
        CHECK((as_eigen(block[k].alignment).array() == as_eigen(one.alignment).array()).all());
        CHECK((as_eigen(block[k].crosslevel).array() == as_eigen(one.crosslevel).array()).all());
    }
    CHECK(block[3].rcond == 0.0);
    CHECK(as_eigen(block[3].alignment).isZero(0.0));
    CHECK(as_eigen(block[3].crosslevel).isZero(0.0));
    // The good lanes against the closed form x_i = b_i / (k_i - w^2 + j w c_i).
    for (std::size_t k : {0u, 2u, 4u, 8u}) {
        const TransferPoint& p = block[k];
        const Vector9c b = input_vector(m, TrackInput::crosslevel, p.omega);
        for (int i = 0; i < 9; ++i) {
            const cd d(m.stiffness(i, i) - p.omega * p.omega, p.omega * m.damping(i, i));
            CHECK(std::abs(p.crosslevel(i) - b(i) / d) <= 1e-14 * std::abs(b(i) / d) + 1e-300);
        }
    }
}

TEST_CASE("lane kernel: near-singular, rank-deficient and NaN matrices are singular",
          "[transfer][kernel][singular]") {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    Matrix9c z;
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j) z(i, j) = {g(rng), g(rng)};
    const double f = 0.8;

    Matrix9c dependent = z;  // row 7 = row 2 + row 5 to rounding: rcond ~ 1e-17
    dependent.row(7) = dependent.row(2) + dependent.row(5);
    TransferPoint p = TransferSolver(model_with_z(dependent, f)).solve(f);
    INFO("rcond of a rank-8 matrix " << p.rcond);
    CHECK(p.singular);
    CHECK(p.rcond < kSingularRcond);
    CHECK(as_eigen(p.alignment).isZero(0.0));

    Matrix9c zero_col = z;
    zero_col.col(4).setZero();
    p = TransferSolver(model_with_z(zero_col, f)).solve(f);
    CHECK(p.singular);
    CHECK(p.rcond == 0.0);

    Matrix9c nan = z;
    nan(3, 6) = {std::numeric_limits<double>::quiet_NaN(), 0.0};
    p = TransferSolver(model_with_z(nan, f)).solve(f);
    CHECK(p.singular);
    CHECK(as_eigen(p.alignment).isZero(0.0));
    CHECK(as_eigen(p.crosslevel).isZero(0.0));

    // Well conditioned but tiny and huge: not singular (the pivots' reciprocals are scaled).
    for (double scale : {1e-150, 1e150}) {
        p = TransferSolver(model_with_z(z * scale, f)).solve(f);
        INFO("scale " << scale << ", rcond " << p.rcond << ", exact " << exact_rcond(z));
        CHECK_FALSE(p.singular);
        const double ratio = p.rcond / exact_rcond(z * scale);
        CHECK(ratio > 1 - 1e-9);
        CHECK(ratio < 3.0);
    }
}

TEST_CASE("lane kernel: a grid solve equals solve(f) point by point, bit for bit",
          "[transfer][kernel]") {
    const VehicleModel m = build_model(sample_hopper_car(), 12.192,
                                       ModelOptions::for_formulation(Formulation::fr9dof));
    const TransferSolver s(m);
    const std::vector<double> f = fr9dof_grid(0.1, 40, 20);  // 146: not a multiple of 8
    const std::vector<TransferPoint> grid = s.solve(f);
    REQUIRE(grid.size() == f.size());
    std::size_t same = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        const TransferPoint one = s.solve(f[k]);
        same += grid[k].f_hz == f[k] && grid[k].omega == one.omega && grid[k].rcond == one.rcond &&
                (as_eigen(grid[k].alignment).array() == as_eigen(one.alignment).array()).all() &&
                (as_eigen(grid[k].crosslevel).array() == as_eigen(one.crosslevel).array()).all();
    }
    CHECK(same == f.size());
}

TEST_CASE("lane kernel: every instruction-set version this CPU runs agrees", "[transfer][kernel]") {
    const std::vector<std::string> versions = transfer_kernel_versions();
    REQUIRE(!versions.empty());
    CHECK(transfer_kernel_version() == versions.front());  // the best is the default
    CHECK_FALSE(select_transfer_kernel("no-such-isa"));
    const VehicleModel m = build_model(sample_hopper_car(), 12.192, ModelOptions{});
    const TransferSolver s(m);
    const std::vector<double> f = log_grid(0.05, 100.0, 203);
    std::vector<std::vector<TransferPoint>> results;
    for (const std::string& v : versions) {
        REQUIRE(select_transfer_kernel(v));
        CHECK(transfer_kernel_version() == v);
        results.push_back(s.solve(f));
        Worst worst;
        for (const TransferPoint& p : results.back()) compare(m, p, worst);
        INFO(v << ": max rel. error " << worst.x << ", rcond / exact in [" << worst.under << ", "
               << worst.over << "]");
        CHECK(worst.x < 1e-12);
        CHECK(worst.under > 1 - 1e-9);
        CHECK(worst.over < 3.0);
    }
    REQUIRE(select_transfer_kernel("auto"));
    CHECK(transfer_kernel_version() == versions.front());
    for (std::size_t v = 1; v < results.size(); ++v)
        for (std::size_t k = 0; k < f.size(); ++k) {
            INFO(versions[v] << " vs " << versions[0] << " at " << f[k] << " Hz");
            CHECK(rel_err(results[v][k].alignment, results[0][k].alignment) < 1e-13);
            CHECK(rel_err(results[v][k].crosslevel, results[0][k].crosslevel) < 1e-13);
            CHECK(std::abs(results[v][k].rcond / results[0][k].rcond - 1) < 1e-10);
        }
}

TEST_CASE("lane kernel: the vectorised sine and cosine agree with libm", "[transfer][kernel]") {
    using K = detail::Lanes<2>;
    std::mt19937_64 rng(42);
    double worst = 0;
    long fallback_checked = 0;
    auto check = [&](double a, double b) {
        K::V x = {a, b}, s, c;
        K::vsincos(x, s, c);
        for (int l = 0; l < 2; ++l) {
            worst =
                std::max({worst, std::abs(s[l] - std::sin(x[l])), std::abs(c[l] - std::cos(x[l]))});
            if (!(std::abs(x[l]) <= detail::kSinCosFastLimit)) ++fallback_checked;
        }
    };
    std::uniform_real_distribution<double> small(-4.0, 4.0),
        big(-detail::kSinCosFastLimit, detail::kSinCosFastLimit);
    for (int i = 0; i < 200000; ++i) check(small(rng), big(rng));
    // Quadrant edges, multiples of pi/4, zero, signed zero, tiny arguments, the limit.
    for (int k = -4000; k <= 4000; ++k)
        check(k * 0.78539816339744830962, std::nextafter(k * 1.5707963267948966, 1e9));
    check(0.0, -0.0);
    check(1e-300, -1e-20);
    check(detail::kSinCosFastLimit, -detail::kSinCosFastLimit);
    check(3 * detail::kSinCosFastLimit, 1.0);  // one lane beyond the limit: both from libm
    INFO("max |vsincos - libm| = " << worst);
    CHECK(worst < 4 * std::numeric_limits<double>::epsilon());  // absolute, on values <= 1
    CHECK(fallback_checked == 1);
    K::V x = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}, s,
         c;
    K::vsincos(x, s, c);
    CHECK(std::isnan(s[0]));
    CHECK(std::isnan(c[1]));
}

namespace {
/// Everything analyse_speed computes, compared exactly (NaN == NaN).
void require_identical(const SpeedResult& a, const SpeedResult& b) {
    REQUIRE(a.speed == b.speed);
    REQUIRE(a.f_hz == b.f_hz);
    REQUIRE(a.rcond == b.rcond);
    for (const auto& [x, y] :
         {std::pair{&a.alignment, &b.alignment}, std::pair{&a.crosslevel, &b.crosslevel}}) {
        REQUIRE(x->transfer.rows() == y->transfer.rows());
        CHECK((as_eigen(x->transfer).array() == as_eigen(y->transfer).array()).all());
        CHECK((as_eigen(x->psd).array() == as_eigen(y->psd).array()).all());
    }
    fr9dof::test::check_same_rms_warnings_stability(a, b);
}
}  // namespace

TEST_CASE("analyse_speed into a reused result equals a fresh one, whatever it held",
          "[analysis][kernel]") {
    const VehicleParams car = sample_hopper_car();
    const TrackPsdParams track = sample_track();
    AnalysisOptions unstable_big;  // 40 m/s is above the critical speed: more warnings
    const std::vector<double> big = log_grid(0.05, 50.0, 1000);
    const std::vector<double> small = fr9dof_grid(0.1, 40, 20);
    AnalysisOptions fr9dof_opt;
    fr9dof_opt.model = ModelOptions::for_formulation(Formulation::fr9dof);
    fr9dof_opt.check_stability = false;

    SpeedResult reused;
    analyse_speed(car, TrackSpectra(track), 40.0, big, unstable_big, reused);
    REQUIRE_FALSE(reused.stability.stable);
    require_identical(reused, analyse_speed(car, TrackSpectra(track), 40.0, big, unstable_big));
    // Smaller grid, other formulation, no stability check, into the big unstable result.
    analyse_speed(car, TrackSpectra(track), 12.192, small, fr9dof_opt, reused);
    require_identical(reused, analyse_speed(car, TrackSpectra(track), 12.192, small, fr9dof_opt));
    // And back to a bigger grid.
    analyse_speed(car, TrackSpectra(track), 20.0, big, AnalysisOptions{}, reused);
    require_identical(reused, analyse_speed(car, TrackSpectra(track), 20.0, big, AnalysisOptions{}));
}
