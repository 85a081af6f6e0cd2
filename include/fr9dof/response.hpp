/// @file response.hpp
/// @brief Response quantities derived from the DOF transfer functions (docs/model.md sec. 6).
///
/// Per unit track input, at circular frequency w, from X = the 9 DOF transfer functions:
///  - the 9 DOFs themselves and their accelerations -w^2 X;
///  - the lateral wheel/rail contact force of axle i (FR9DOF's per-wheel expression)
///      F_i = sum_k (a_ik + j w b_ik) X_k          (complex product; corrected)
///    or FR9DOF's literal real/imaginary combination plus the static wheel force;
///  - the lateral position of the resultant centerplate force
///      e = (I_roll/W_c)(-w^2 phi_C) - h (phi_C - w^2 x_C / g)      [m]
///  - the lateral centerplate force  F_cp = W_c (phi_C - w^2 x_C / g)   [N].
#pragma once

#include <array>
#include <complex>
#include <string_view>

#include "fr9dof/export.hpp"
#include "fr9dof/transfer.hpp"
#include "fr9dof/vehicle.hpp"

namespace fr9dof {

/// Number of response quantities: 9 DOFs, 4 axle forces, 2 centerplate quantities.
inline constexpr int kQuantities = 15;
/// Index of the first axle force and of the two centerplate quantities.
inline constexpr int kAxleForce0 = 9;
inline constexpr int kCenterplatePosition = 13;
inline constexpr int kCenterplateForce = 14;

/// The 15 response quantities per unit input, in the order above (fr9dof/matrix.hpp).
using QuantityVector = FixedMatrix<std::complex<double>, kQuantities, 1>;

/// @brief Names used in files: the 9 dof_names(), "axle_1_lateral_force" .. "axle_4_lateral_force",
/// "centerplate_force_lateral_position", "centerplate_lateral_force".
FR9DOF_API const std::array<std::string_view, kQuantities>& quantity_names() noexcept;

/// @brief Dimension of quantity q per unit input (its PSD is in (dimension)^2/Hz).
FR9DOF_API Dimension quantity_dimension(int q) noexcept;

/// @brief All 15 response quantities per unit input at w [rad/s] from the DOF transfer x.
/// @param[in] input which input x responds to: only FR9DOF's static force term (D5) depends
///   on it, because FR9DOF adds a force [lb] to a force per unit input [lb/ft] or [lb/rad];
///   the fr9dof formulation keeps that per foot of alignment in every unit system.
FR9DOF_API QuantityVector response_quantities(const VehicleModel& model, double omega, const Vector9c& x,
                                   TrackInput input = TrackInput::alignment);

/// @brief response_quantities with the frequency-independent coefficients worked out once
/// per model: what analyse_speed uses on a grid. Same results as response_quantities to
/// rounding; keeps a copy of what it needs, so the model may go away.
class FR9DOF_API ResponseEvaluator {
public:
    explicit ResponseEvaluator(const VehicleModel& model);
    /// @brief All 15 response quantities per unit input at w [rad/s] (see response_quantities).
    QuantityVector operator()(double omega, const Vector9c& x, TrackInput input) const;
    /// @brief The same into `out` (no temporary: for loops over a grid).
    void evaluate(double omega, const Vector9c& x, TrackInput input, QuantityVector& out) const;

private:
    struct Axle {
        double a_x, bx_per_w, a_t, bt_per_w, a_w, bw_per_w;  ///< force coefficients
        double static_alignment, static_crosslevel;          ///< FR9DOF's TERM44 [D5]
    };
    std::array<Axle, 4> axle_{};
    double wc_ = 0, t65_ = 0, h2_ = 0, g_ = 0;  ///< W_c [N], I_roll/W_c [m s^2], h [m], g [m/s^2]
    bool complex_product_ = true;
};

/// @brief Accelerations -w^2 X of the 9 DOFs [m/s^2 or rad/s^2 per unit input].
FR9DOF_API Vector9c accelerations(double omega, const Vector9c& x);

}  // namespace fr9dof
