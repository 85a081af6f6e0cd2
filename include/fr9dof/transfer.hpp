/// @file transfer.hpp
/// @brief Transfer functions of the 9 DOFs to both track inputs, eqs. (18)-(27).
///
/// At each circular frequency w the solver factorises Z(w) = (K - w^2 M) + j w C once
/// (LU with partial pivoting, fixed-size, no heap) and solves it for both right-hand
/// sides  b_a(w) = (B_a0 + j w B_a1) U8(w)  and  b_c(w) = (B_c0 + j w B_c1) U4(w),
/// U_i = exp(j w l_i / V) the wheelset time delays. No inverse is formed.
/// A singular or badly conditioned Z is reported with its frequency (rcond, flag),
/// never returned as numbers.
#pragma once

#include <complex>

#include "fr9dof/vehicle.hpp"

namespace fr9dof {

/// @brief The two track inputs.
enum class TrackInput { alignment, crosslevel };

/// Reciprocal condition number (1-norm estimate) below which Z(w) counts as singular.
inline constexpr double kSingularRcond = 1e-14;

/// @brief Transfer functions at one frequency, per unit input amplitude.
struct TransferPoint {
    double f_hz = 0;      ///< frequency [Hz]
    double omega = 0;     ///< circular frequency used in Z(w) [rad/s] (6.2832 f in fr9dof)
    Vector9c alignment;   ///< X / u_a : [m/m] for lateral DOFs, [rad/m] for angles
    Vector9c crosslevel;  ///< X / u_phi : [m/rad] for lateral DOFs, [rad/rad] for angles
    double rcond = 0;     ///< reciprocal condition estimate of Z(w)
    bool singular = false;///< rcond < kSingularRcond: alignment/crosslevel are zero, not valid
};

/// @brief Solves eq. (18) for a fixed model; cheap to copy, thread-safe to share (const).
class TransferSolver {
public:
    explicit TransferSolver(const VehicleModel& model);
    /// @brief Transfer functions at f [Hz] (w = 2 pi f, or 6.2832 f in FR9DOF's formulation).
    TransferPoint solve(double f_hz) const;
    /// @brief The circular frequency the model uses for f [Hz] [rad/s].
    double omega_of(double f_hz) const noexcept;
    const VehicleModel& model() const noexcept { return model_; }

private:
    VehicleModel model_;
};

/// @brief The right-hand side b(w) of eq. (18) for one input, per unit amplitude.
Vector9c input_vector(const VehicleModel& model, TrackInput input, double omega);

}  // namespace fr9dof
