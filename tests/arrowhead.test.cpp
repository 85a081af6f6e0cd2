// The arrowhead factorisation of the transfer kernel (lib/detail/lane_lu.hpp, issue 22):
// it runs only where the model's front-truck/rear-truck blocks are exactly zero, pivots
// inside each truck's block, and falls back to the dense factorisation per lane where the
// dense search would have taken a car-body row as a truck column's pivot (or a truck
// pivot is zero); so its results are the dense kernel's bit for bit. Checked against the dense kernel
// on random cars in both formulations, against Eigen's LU where a truck block needs
// pivoting, the structure check, and the per-lane fallback.
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "../lib/detail/certified_solve.hpp"
#include "../lib/detail/lane_lu.hpp"  // arrow_zero
#include "fr9dof/eigen.hpp"
#include "fr9dof/fr9dof.hpp"
#include "support/approx.hpp"
#include "support/kernel_models.hpp"

using namespace fr9dof;
using cd = std::complex<double>;
using fr9dof::test::Matrix9c;
using fr9dof::test::exact_rcond;
using fr9dof::test::model_with_z;
using fr9dof::test::z_of;

namespace {

detail::KernelPlan plan(bool arrowhead) {
    detail::KernelPlan p;
    p.arrowhead = arrowhead;
    return p;
}

std::vector<TransferPoint> solve(const VehicleModel& m, const std::vector<double>& f,
                                 bool arrowhead) {
    std::vector<TransferPoint> out(f.size());
    detail::solve_certified(TransferSolver(m), f.data(), f.size(), plan(arrowhead), out.data());
    return out;
}

double rel_diff(const Vector9c& a, const Vector9c& b) {
    const double n = as_eigen(b).norm();
    return n > 0 ? (as_eigen(a) - as_eigen(b)).norm() / n : (as_eigen(a) - as_eigen(b)).norm();
}

Matrix9c random_arrowhead(std::mt19937_64& rng) {
    std::normal_distribution<double> g(0.0, 1.0);
    Matrix9c z;
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j)
            z(i, j) = detail::Lanes<2>::arrow_zero(i, j) ? cd(0.0, 0.0) : cd(g(rng), g(rng));
    return z;
}

}  // namespace

TEST_CASE("arrowhead: the sample car's models have the structure", "[transfer][arrowhead]") {
    for (Formulation form : {Formulation::fr9dof, Formulation::corrected})
        for (double v : {1.0, 12.192, 60.0})
            CHECK(detail::has_arrowhead_structure(
                build_model(sample_hopper_car(), v, ModelOptions::for_formulation(form))));
    VehicleModel coupled = build_model(sample_hopper_car(), 12.192, ModelOptions{});
    coupled.stiffness(1, 4) = 1e-300;  // any coupling, however small, fails the check
    CHECK_FALSE(detail::has_arrowhead_structure(coupled));
    CHECK_FALSE(detail::plan_kernel(coupled, 0).arrowhead);
    coupled = build_model(sample_hopper_car(), 12.192, ModelOptions{});
    coupled.mass(5, 0) = -1.0;
    CHECK_FALSE(detail::has_arrowhead_structure(coupled));
}

TEST_CASE("arrowhead: random cars in both formulations agree with the dense kernel bit for bit",
          "[transfer][arrowhead]") {
    const unsigned seed = 2201;
    INFO("seed " << seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> factor(0.3, 3.0);
    const std::vector<double> f = log_grid(0.001, 50.0, 301);
    double worst = 0;
    int cars = 0;
    std::size_t identical = 0, points = 0;
    for (int trial = 0; trial < 40; ++trial) {
        VehicleParams car = sample_hopper_car();
        for (const auto& field : parameter_fields()) field.ref(car) *= factor(rng);
        const Formulation form = trial % 2 ? Formulation::fr9dof : Formulation::corrected;
        const double v = 2.0 + 60.0 * factor(rng) / 3.0;
        VehicleModel m;
        try {
            m = build_model(car, v, ModelOptions::for_formulation(form));
        } catch (const Error&) {
            continue;  // a combination the rules reject
        }
        REQUIRE(detail::has_arrowhead_structure(m));
        ++cars;
        const std::vector<TransferPoint> a = solve(m, f, true), d = solve(m, f, false);
        for (std::size_t k = 0; k < f.size(); ++k) {
            REQUIRE(a[k].singular == d[k].singular);
            identical += a[k].rcond == d[k].rcond &&
                         (as_eigen(a[k].alignment).array() == as_eigen(d[k].alignment).array()).all() &&
                         (as_eigen(a[k].crosslevel).array() == as_eigen(d[k].crosslevel).array()).all();
            ++points;
            if (d[k].singular) continue;
            worst = std::max({worst, rel_diff(a[k].alignment, d[k].alignment),
                              rel_diff(a[k].crosslevel, d[k].crosslevel)});
            CHECK(fr9dof::test::within_rel(a[k].rcond, d[k].rcond, 1e-6, 0.0));
        }
    }
    INFO(cars << " cars, largest relative difference " << worst);
    CHECK(cars >= 20);
    CHECK(worst < 1e-12);
    CHECK(identical == points);  // bit for bit: the same pivots, the same operations
}

TEST_CASE("arrowhead: pivoting inside a truck block matches Eigen's LU",
          "[transfer][arrowhead]") {
    std::mt19937_64 rng(5);
    const double f = 0.9;
    for (int trial = 0; trial < 50; ++trial) {
        Matrix9c z = random_arrowhead(rng);
        // Tiny leading entries of each truck block: its pivots must come from its other rows.
        z(0, 0) *= 1e-9;
        z(3, 3) *= 1e-9;
        z(1, 1) *= 1e-7;
        z(4, 4) *= 1e-7;
        const VehicleModel m = model_with_z(z, f);
        const TransferPoint a = solve(m, {f}, true)[0];
        const Eigen::PartialPivLU<Matrix9c> lu(z);
        const Vector9c xa = to_fixed(
            lu.solve(as_eigen(input_vector(m, TrackInput::alignment, a.omega))).eval());
        const Vector9c xc = to_fixed(
            lu.solve(as_eigen(input_vector(m, TrackInput::crosslevel, a.omega))).eval());
        INFO("trial " << trial);
        REQUIRE_FALSE(a.singular);
        CHECK(rel_diff(a.alignment, xa) < 1e-12);
        CHECK(rel_diff(a.crosslevel, xc) < 1e-12);
    }
}

TEST_CASE("arrowhead: a large body multiplier or a zero truck pivot takes the dense lane",
          "[transfer][arrowhead]") {
    std::mt19937_64 rng(9);
    const double f = 1.1;
    Matrix9c big = random_arrowhead(rng);
    big.block<3, 3>(6, 0) *= 1e4;  // body rows in the front truck's columns: multipliers >> 64
    Matrix9c zero_pivot = random_arrowhead(rng);
    zero_pivot.block<3, 1>(0, 2).setZero();  // the front truck's block is singular, Z is not
    for (const Matrix9c& z : {big, zero_pivot}) {
        const VehicleModel m = model_with_z(z, f);
        // Alone and in a block of ordinary lanes: the dense kernel's result bit for bit.
        const std::vector<double> grid = {0.2, 0.4, f, 1.7, 2.3};
        CHECK(solve(m, grid, true)[2].rcond == solve(m, grid, false)[2].rcond);
        const TransferPoint a = solve(m, {f}, true)[0], d = solve(m, {f}, false)[0];
        REQUIRE_FALSE(d.singular);
        CHECK_FALSE(a.singular);
        CHECK(a.rcond == d.rcond);
        CHECK((as_eigen(a.alignment).array() == as_eigen(d.alignment).array()).all());
        CHECK((as_eigen(a.crosslevel).array() == as_eigen(d.crosslevel).array()).all());
    }
}
