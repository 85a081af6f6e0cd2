// Models with a chosen Z(f), for the tests of the transfer kernel, its certified condition
// guard and the arrowhead LU (lane_kernel, certified_guard, arrowhead): one copy of the
// construction and of the exact reference rcond.
#pragma once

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

}  // namespace fr9dof::test
