// The certified condition guard (lib/detail/certified_solve.hpp, issue 22): where a proven
// lower bound of rcond reaches the threshold it replaces the Hager-Higham estimate, and
// everywhere else the estimate is computed as before. Checked: the bound never exceeds the
// exact rcond (random matrices of every conditioning, the sample car), the solutions and
// every uncertified rcond are bit for bit TransferSolver::solve's, points near singularity
// (the singular threshold, the ill-conditioned threshold crossed) go through the fallback,
// and a case computed without tables and with the guard certifying keeps analyse_speed's
// RMS values, shares, flag and warnings bit for bit.
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "../lib/detail/analysis_work.hpp"
#include "../lib/detail/certified_solve.hpp"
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

namespace {

bool same_solution(const TransferPoint& a, const TransferPoint& b) {
    return a.f_hz == b.f_hz && a.omega == b.omega && a.singular == b.singular &&
           (as_eigen(a.alignment).array() == as_eigen(b.alignment).array()).all() &&
           (as_eigen(a.crosslevel).array() == as_eigen(b.crosslevel).array()).all();
}

/// Solves f with and without certification; checks what the guard promises, returns the
/// number of certified points.
int check_grid(const TransferSolver& s, const std::vector<double>& f, double threshold,
               bool exact_check) {
    const std::vector<TransferPoint> est = s.solve(f);
    std::vector<TransferPoint> cert(f.size());
    detail::solve_certified(s, f.data(), f.size(), threshold, cert.data());
    int certified = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        INFO("f = " << f[k] << " Hz, estimate " << est[k].rcond << ", certified " << cert[k].rcond);
        REQUIRE(same_solution(est[k], cert[k]));
        if (cert[k].rcond == est[k].rcond) continue;  // the estimate (or a bound equal to it)
        ++certified;
        // A certified point: the bound clears the threshold with the margin and is below
        // the estimate (an upper bound of the true rcond) and the exact rcond.
        CHECK(cert[k].rcond >= detail::kCertifyMargin * threshold);
        CHECK(cert[k].rcond <= est[k].rcond * (1 + 1e-12));  // both exact for a diagonal Z
        if (exact_check)
            CHECK(cert[k].rcond <= exact_rcond(z_of(s.model(), est[k].omega)) * (1 + 1e-12));
    }
    return certified;
}

}  // namespace

TEST_CASE("certified guard: the sample car certifies, solutions bit for bit",
          "[transfer][kernel][guard]") {
    const std::vector<double> f = log_grid(0.001, 40.0, 203);  // 203: not a multiple of 8
    for (Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
        for (double v : {5.0, 12.192, 30.0, 60.0}) {
            const VehicleModel m =
                build_model(sample_hopper_car(), v, ModelOptions::for_formulation(form));
            INFO("V = " << v);
            const int certified = check_grid(TransferSolver(m), f, 1e-10, true);
            CHECK(certified == int(f.size()));  // the sample car's rcond is far above 1e-10
        }
    }
}

TEST_CASE("certified guard: the bound never exceeds the exact rcond of random matrices",
          "[transfer][kernel][guard]") {
    std::mt19937_64 rng(22);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> e(-8.0, 0.0);
    const double f = 0.7;
    int certified = 0;
    for (int trial = 0; trial < 300; ++trial) {
        Matrix9c z;
        for (int i = 0; i < 9; ++i)
            for (int j = 0; j < 9; ++j) z(i, j) = {g(rng), g(rng)};
        // Graded columns and rows: conditioning from ~1 to ~1e-16, every pivot order.
        for (int j = 0; j < 9; ++j) z.col(j) *= std::pow(10.0, e(rng));
        if (trial % 3 == 0)
            for (int i = 0; i < 9; ++i) z.row(i) *= std::pow(10.0, e(rng));
        INFO("trial " << trial);
        certified += check_grid(TransferSolver(model_with_z(z, f)), {f}, 1e-12, true);
    }
    INFO(certified << " of 300 certified");
    CHECK(certified > 30);  // the bound is useful, not only safe
    CHECK(certified < 300);  // and the fallback ran
}

TEST_CASE("certified guard: points near singularity fall back to the estimate",
          "[transfer][kernel][guard][singular]") {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    Matrix9c z;
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j) z(i, j) = {g(rng), g(rng)};
    const double f = 0.8;
    const double threshold = 1e-10;  // analyse_speed's ill-conditioned default
    // Rank 8 to rounding (below the singular threshold), a zero column, a NaN, and columns
    // nearly dependent so that rcond crosses the ill-conditioned threshold (~1e-9 .. 1e-12).
    std::vector<Matrix9c> cases;
    Matrix9c dependent = z;
    dependent.row(7) = dependent.row(2) + dependent.row(5);
    cases.push_back(dependent);
    Matrix9c zero_col = z;
    zero_col.col(4).setZero();
    cases.push_back(zero_col);
    Matrix9c nan = z;
    nan(3, 6) = {std::numeric_limits<double>::quiet_NaN(), 0.0};
    cases.push_back(nan);
    for (double eps : {1e-8, 1e-9, 1e-10, 1e-11, 1e-12}) {
        Matrix9c near = z;
        near.col(7) = near.col(1) + eps * near.col(7);
        cases.push_back(near);
    }
    for (std::size_t c = 0; c < cases.size(); ++c) {
        const TransferSolver s(model_with_z(cases[c], f));
        const TransferPoint est = s.solve(f);
        TransferPoint cert;
        detail::solve_certified(s, &f, 1, threshold, &cert);
        INFO("case " << c << ": estimate " << est.rcond << ", certified " << cert.rcond);
        REQUIRE(same_solution(est, cert));
        CHECK(cert.rcond == est.rcond);  // not certified: the estimate itself
    }
    // The singular oscillators: the singular lane and its neighbours in one block.
    const double f0 = 1.25;
    const TransferSolver s(test::singular_oscillators(f0));
    const std::vector<double> grid = {0.3, 0.5, 0.9, f0, 1.6, 2.0, 2.5, 3.0, 3.5};
    CHECK(check_grid(s, grid, threshold, false) > 0);
    TransferPoint p;
    detail::solve_certified(s, &f0, 1, threshold, &p);
    CHECK(p.singular);
    CHECK(p.rcond == 0.0);
}

namespace {
using fr9dof::test::same_double;

void require_same_case(const SpeedResult& lean, const SpeedResult& full, bool tables) {
    for (const auto& [x, y] : {std::pair{&lean.alignment, &full.alignment},
                               std::pair{&lean.crosslevel, &full.crosslevel}}) {
        if (tables) {
            REQUIRE(x->transfer.rows() == y->transfer.rows());
            CHECK((as_eigen(x->transfer).array() == as_eigen(y->transfer).array()).all());
            CHECK(std::equal(x->psd.data(), x->psd.data() + x->psd.size(), y->psd.data(),
                             same_double));
        } else {
            CHECK(x->transfer.rows() == 0);
            CHECK(x->psd.rows() == 0);
        }
    }
    fr9dof::test::check_same_rms_warnings_stability(lean, full);
}
}  // namespace

TEST_CASE("certified guard: a case without tables keeps analyse_speed's results bit for bit",
          "[analysis][guard]") {
    const VehicleParams car = sample_hopper_car();
    const TrackSpectra track(sample_track());
    const std::vector<double> f = log_grid(0.1, 20.0, 1000);
    for (Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
        AnalysisOptions opt;
        opt.model = ModelOptions::for_formulation(form);
        for (double v : {12.192, 40.0}) {  // 40 m/s: unstable, more warnings
            INFO("V = " << v);
            const SpeedResult full = analyse_speed(car, track, v, f, opt);
            for (bool tables : {false, true}) {
                SpeedResult lean;
                detail::SpeedWork work;
                work.tables = tables;
                work.certify_guard = true;
                detail::analyse_speed_work(car, track, v, f, opt, lean, work);
                require_same_case(lean, full, tables);
            }
        }
    }
    // The ill-conditioned warning with a threshold no point certifies: every point then
    // gets the estimate, and the warning names the same frequency and value.
    AnalysisOptions strict;
    strict.ill_conditioned_rcond = 0.5;
    const SpeedResult full = analyse_speed(car, track, 20.0, f, strict);
    REQUIRE(!full.warnings.empty());
    SpeedResult lean;
    detail::SpeedWork work;
    work.tables = false;
    work.certify_guard = true;
    detail::analyse_speed_work(car, track, 20.0, f, strict, lean, work);
    require_same_case(lean, full, false);
}

TEST_CASE("stability flag: eigenvalues first give modes()' maximum real part bit for bit",
          "[stability][guard]") {
    const VehicleParams car = sample_hopper_car();
    for (Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
        for (double v = 2.0; v <= 80.0; v += 6.5) {
            const VehicleModel m = build_model(car, v, ModelOptions::for_formulation(form));
            const StabilityFlag flag = stability_flag(m);
            double max_real = -std::numeric_limits<double>::infinity();
            bool stable = true;
            for (const Mode& mode : modes(m)) {
                max_real = std::max(max_real, mode.eigenvalue.real());
                stable = stable && mode.damping_ratio > 0.0 && mode.eigenvalue.real() < 0.0;
            }
            INFO("V = " << v);
            CHECK(flag.max_real_part == max_real);
            CHECK(flag.stable == stable);
            CHECK(flag.unstable_modes.empty() == stable);
        }
    }
}
