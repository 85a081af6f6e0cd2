/// @file models.hpp
/// @brief Test models built from the sample car's input matrices.
#pragma once

#include "fr9dof/fr9dof.hpp"

namespace fr9dof::test {

/// @brief Nine uncoupled oscillators (M = I, K diagonal, one damper on DOF 6) whose Z(f0)
/// has an exactly zero first column: w0^2 = k_1 with w0 = omega_of(f0), so Z is singular at
/// f0 [Hz] and regular at every other frequency. The sample car's input matrices and delays.
inline VehicleModel singular_oscillators(double f0_hz) {
    VehicleModel m = build_model(sample_hopper_car(), 12.192, ModelOptions{});
    const double w0 = TransferSolver(m).omega_of(f0_hz);
    m.mass.setIdentity();
    m.damping.setZero();
    m.stiffness.setZero();
    m.stiffness(0, 0) = w0 * w0;
    for (int i = 1; i < 9; ++i) m.stiffness(i, i) = 3.0 * (i + 1);
    m.damping(5, 5) = 0.2;
    return m;
}

}  // namespace fr9dof::test
