// Models with a chosen Z(f), for the tests of the transfer kernel, its certified condition
// guard and the arrowhead LU (lane_kernel, certified_guard, arrowhead): one copy of the
// construction and of the exact reference rcond.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include <Eigen/Dense>

#include "fr9dof/eigen.hpp"
#include "fr9dof/fr9dof.hpp"

namespace fr9dof::test {

using Matrix9c = Eigen::Matrix<std::complex<double>, 9, 9>;

/// A model whose Z(f) is exactly `z` at the frequency f (M = 0, K = Re z, C = Im z / w),
/// with the sample car's input matrices and delays.
inline VehicleModel model_with_z(const Matrix9c& z, double f_hz) {
    VehicleModel m = build_model(sample_hopper_car(), 12.192, ModelOptions{});
    const double w = TransferSolver(m).omega_of(f_hz);
    m.mass.setZero();
    as_eigen(m.stiffness) = z.real();
    as_eigen(m.damping) = z.imag() / w;
    return m;
}

/// Z(f) of a model, as the kernel forms it.
inline Matrix9c z_of(const VehicleModel& m, double w) {
    Matrix9c z;
    z.real() = as_eigen(m.stiffness) - w * w * as_eigen(m.mass);
    z.imag() = w * as_eigen(m.damping);
    return z;
}

/// The exact reciprocal 1-norm condition number of z (from its inverse) [-].
inline double exact_rcond(const Matrix9c& z) {
    const Matrix9c inv = z.fullPivLu().inverse();
    return 1.0 /
           (z.cwiseAbs().colwise().sum().maxCoeff() * inv.cwiseAbs().colwise().sum().maxCoeff());
}

/// Equal doubles, NaN equal to NaN (bit-for-bit comparisons of results).
inline bool same_double(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

/// What every analyse_speed result holds whatever its tables, compared exactly: the rms and
/// band shares of both inputs, the warnings (code and text) and the stability verdict.
inline void check_same_rms_warnings_stability(const SpeedResult& a, const SpeedResult& b) {
    for (const auto& [x, y] :
         {std::pair{&a.alignment, &b.alignment}, std::pair{&a.crosslevel, &b.crosslevel}}) {
        for (int q = 0; q < kSpectra; ++q) {
            CHECK(same_double(x->rms[q], y->rms[q]));
            CHECK(same_double(x->cutoff_share[q], y->cutoff_share[q]));
        }
    }
    REQUIRE(a.warnings.size() == b.warnings.size());
    for (std::size_t k = 0; k < a.warnings.size(); ++k) {
        CHECK(a.warnings[k].code == b.warnings[k].code);
        CHECK(a.warnings[k].message == b.warnings[k].message);
    }
    CHECK(a.stability.checked == b.stability.checked);
    CHECK(a.stability.stable == b.stability.stable);
    CHECK(same_double(a.stability.max_real_part, b.stability.max_real_part));
    CHECK(a.stability.unstable_modes == b.stability.unstable_modes);
}

}  // namespace fr9dof::test
