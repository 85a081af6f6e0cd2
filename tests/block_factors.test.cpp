// factor_block / solve_block (lib/detail/certified_solve.hpp): the lane kernel's LU of Z(w)
// at a block of frequencies, reused for many right-hand sides (the entry point the exact
// sensitivities need, issue 25). Checked against Eigen's PartialPivLU solve of the same Z
// (1e-12 relative) on the sample car in both formulations, against TransferSolver::solve's
// own solution for the input vectors (1e-12), for 1..40 right-hand sides and 1..8
// frequencies, on every kernel version; solve_block_split (the right-hand sides in the lanes'
// layout, the exact sensitivities' path) gives solve_block's solutions bit for bit; a
// singular frequency is flagged; misuse is refused.
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <complex>
#include <random>
#include <string>
#include <vector>

#include "../lib/detail/certified_solve.hpp"
#include "../lib/detail/kernel.hpp"
#include "fr9dof/eigen.hpp"
#include "fr9dof/fr9dof.hpp"
#include "support/kernel_models.hpp"

using namespace fr9dof;
using cd = std::complex<double>;
using fr9dof::test::Matrix9c;
using fr9dof::test::z_of;

namespace {

using Vec9 = Eigen::Matrix<cd, 9, 1>;

double rel(const Vec9& a, const Vec9& b) { return (a - b).norm() / b.norm(); }

}  // namespace

TEST_CASE("block factors: many right-hand sides agree with Eigen's LU and the kernel's solve",
          "[transfer][factors]") {
    std::mt19937_64 rng(2501);
    std::normal_distribution<double> g(0.0, 1.0);
    int versions = 0;
    for (const std::string& version : detail::transfer_kernel_versions()) {
        INFO("kernel " << version);
        REQUIRE(detail::select_transfer_kernel(version));
        ++versions;
        for (Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
            const VehicleModel m = build_model(sample_hopper_car(), 20.0,
                                               ModelOptions::for_formulation(form));
            const TransferSolver solver(m);
            const std::vector<double> f = log_grid(0.05, 30.0, 23);
            for (int count : {1, 3, 8}) {
                for (int nrhs : {1, 2, 5, 40}) {
                    INFO(count << " frequencies, " << nrhs << " right-hand sides");
                    std::vector<double> w(static_cast<std::size_t>(count));
                    for (int l = 0; l < count; ++l) w[std::size_t(l)] = solver.omega_of(f[std::size_t(l) * 2]);
                    detail::BlockFactors lu;
                    detail::factor_block(m, w.data(), count, lu);
                    std::vector<cd> b(std::size_t(count * nrhs * 9));
                    for (cd& x : b) x = {g(rng), g(rng)};
                    // The first right-hand side at each frequency: the alignment input.
                    for (int l = 0; l < count; ++l) {
                        const Vector9c u = input_vector(m, TrackInput::alignment, w[std::size_t(l)]);
                        for (int i = 0; i < 9; ++i) b[std::size_t(l * nrhs * 9 + i)] = u(i);
                    }
                    const std::vector<cd> b0 = b;
                    detail::solve_block(lu, nrhs, b.data());
                    for (int l = 0; l < count; ++l) {
                        CHECK_FALSE(lu.singular[l]);
                        const Matrix9c z = z_of(m, w[std::size_t(l)]);
                        const Eigen::PartialPivLU<Matrix9c> ref(z);
                        for (int r = 0; r < nrhs; ++r) {
                            const std::size_t at = std::size_t((l * nrhs + r) * 9);
                            const Vec9 x = Eigen::Map<const Vec9>(b.data() + at);
                            const Vec9 rhs = Eigen::Map<const Vec9>(b0.data() + at);
                            CHECK(rel(x, ref.solve(rhs)) < 1e-12);
                            CHECK((z * x - rhs).norm() / rhs.norm() < 1e-11);  // a real solve
                        }
                        const TransferPoint tp = solver.solve(f[std::size_t(l) * 2]);
                        const Vec9 x0 = Eigen::Map<const Vec9>(b.data() + std::size_t(l * nrhs * 9));
                        CHECK(rel(x0, as_eigen(tp.alignment)) < 1e-12);
                    }
                }
            }
        }
    }
    REQUIRE(detail::select_transfer_kernel("auto"));
    CHECK(versions >= 1);
}

TEST_CASE("block factors: the lanes' layout gives solve_block's solutions bit for bit",
          "[transfer][factors]") {
    std::mt19937_64 rng(2503);
    std::normal_distribution<double> g(0.0, 1.0);
    constexpr std::size_t L = kTransferBlock;
    for (const std::string& version : detail::transfer_kernel_versions()) {
        INFO("kernel " << version);
        REQUIRE(detail::select_transfer_kernel(version));
        for (Formulation form : {Formulation::fr9dof, Formulation::corrected}) {
            const VehicleModel m = build_model(sample_hopper_car(), 20.0,
                                               ModelOptions::for_formulation(form));
            const TransferSolver solver(m);
            const std::vector<double> f = log_grid(0.05, 30.0, 17);
            for (int count : {1, 3, 5, 8}) {
                for (int nrhs : {1, 3, 4, 7, 40}) {
                    INFO(count << " frequencies, " << nrhs << " right-hand sides");
                    std::vector<double> w(static_cast<std::size_t>(count));
                    for (int l = 0; l < count; ++l) w[std::size_t(l)] = solver.omega_of(f[std::size_t(l) * 2]);
                    detail::BlockFactors lu;
                    detail::factor_block(m, w.data(), count, lu);
                    const auto R = std::size_t(nrhs);
                    std::vector<cd> b(std::size_t(count) * R * 9);
                    for (cd& x : b) x = {g(rng), g(rng)};
                    // The same values in the lanes' layout; lanes >= count zero.
                    std::vector<double> s(9 * 2 * R * L, 0.0);
                    for (std::size_t l = 0; l < std::size_t(count); ++l)
                        for (std::size_t r = 0; r < R; ++r)
                            for (std::size_t i = 0; i < 9; ++i) {
                                s[(i * 2 * R + r) * L + l] = b[(l * R + r) * 9 + i].real();
                                s[(i * 2 * R + r) * L + R * L + l] = b[(l * R + r) * 9 + i].imag();
                            }
                    detail::solve_block(lu, nrhs, b.data());
                    detail::solve_block_split(lu, nrhs, s.data());
                    for (std::size_t l = 0; l < std::size_t(count); ++l)
                        for (std::size_t r = 0; r < R; ++r)
                            for (std::size_t i = 0; i < 9; ++i) {
                                CHECK(s[(i * 2 * R + r) * L + l] == b[(l * R + r) * 9 + i].real());
                                CHECK(s[(i * 2 * R + r) * L + R * L + l] ==
                                      b[(l * R + r) * 9 + i].imag());
                            }
                    for (std::size_t l = std::size_t(count); l < L; ++l)  // zero stays zero
                        for (std::size_t i = 0; i < 9; ++i) CHECK(s[(i * 2 * R) * L + l] == 0.0);
                }
            }
        }
    }
    REQUIRE(detail::select_transfer_kernel("auto"));
    detail::BlockFactors unset;
    std::vector<double> s(9 * 2 * L, 0.0);
    CHECK_THROWS_AS(detail::solve_block_split(unset, 1, s.data()), Error);
}

TEST_CASE("block factors: a singular frequency is flagged, misuse refused", "[transfer][factors]") {
    std::mt19937_64 rng(2502);
    std::normal_distribution<double> g(0.0, 1.0);
    Matrix9c z;
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j) z(i, j) = {g(rng), g(rng)};
    z.col(4).setZero();  // singular at every frequency: a zero column
    const VehicleModel m = fr9dof::test::model_with_z(z, 2.0);
    const double w[2] = {TransferSolver(m).omega_of(2.0), TransferSolver(m).omega_of(3.0)};
    detail::BlockFactors lu;
    detail::factor_block(m, w, 2, lu);
    CHECK(lu.singular[0]);
    CHECK(lu.singular[1]);
    std::vector<cd> b(18, cd(1.0, 0.0));
    detail::solve_block(lu, 1, b.data());  // runs, no trap (values not meaningful)
    CHECK_THROWS_AS(detail::factor_block(m, w, 0, lu), Error);
    CHECK_THROWS_AS(detail::factor_block(m, w, 9, lu), Error);
    CHECK_THROWS_AS(detail::solve_block(lu, -1, b.data()), Error);
    detail::BlockFactors unset;
    CHECK_THROWS_AS(detail::solve_block(unset, 1, b.data()), Error);
}
