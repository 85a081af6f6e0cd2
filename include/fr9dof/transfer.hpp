/// @file transfer.hpp
/// @brief Transfer functions of the 9 DOFs to both track inputs, eqs. (18)-(27).
///
/// At each circular frequency w the solver factorises Z(w) = (K - w^2 M) + j w C once
/// (LU with partial pivoting, no heap) and solves it for both right-hand sides
/// b_a(w) = (B_a0 + j w B_a1) U8(w)  and  b_c(w) = (B_c0 + j w B_c1) U4(w),
/// U_i = exp(-+ j w l_i / V) the wheelset time delays. No inverse is formed.
/// A singular or badly conditioned Z is reported with its frequency (rcond, flag),
/// never returned as numbers.
///
/// Frequencies are solved kTransferBlock at a time, one per SIMD lane (lib/detail/lane_lu.hpp,
/// docs/performance.md): pass a whole grid to solve(const std::vector<double>&) or
/// solve(const double*, std::size_t, TransferPoint*) for speed. A frequency's result does
/// not depend on which other frequencies share its block, and solve(f) of one frequency
/// returns bit for bit what the grid solve returns for it.
#pragma once

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/vehicle.hpp"

namespace fr9dof {

/// Reciprocal condition number (1-norm estimate) below which Z(w) counts as singular.
inline constexpr double kSingularRcond = 1e-14;

/// Frequencies per block of the solve kernel (SIMD lanes).
inline constexpr int kTransferBlock = 8;

/// @brief Transfer functions at one frequency, per unit input amplitude.
struct TransferPoint {
    double f_hz = 0;        ///< frequency [Hz]
    double omega = 0;       ///< circular frequency used in Z(w) [rad/s] (6.2832 f in fr9dof)
    Vector9c alignment;     ///< X / u_a : [m/m] for lateral DOFs, [rad/m] for angles
    Vector9c crosslevel;    ///< X / u_phi : [m/rad] for lateral DOFs, [rad/rad] for angles
    double rcond = 0;       ///< reciprocal 1-norm condition estimate of Z(w) (LAPACK zgecon's
                            ///< Hager-Higham estimator), 0 where a pivot is zero or not finite
    bool singular = false;  ///< rcond < kSingularRcond: alignment/crosslevel are zero, not valid
};

/// @brief Solves eq. (18) for a fixed model; cheap to copy, thread-safe to share (const).
class FR9DOF_API TransferSolver {
public:
    explicit TransferSolver(const VehicleModel& model);
    /// @brief Transfer functions at f [Hz] (w = 2 pi f, or 6.2832 f in FR9DOF's formulation).
    TransferPoint solve(double f_hz) const;
    /// @brief Transfer functions at each f_hz[k] [Hz], k < count, into out[k] (kTransferBlock
    /// frequencies per kernel call). out must hold count points; it may not alias f_hz.
    void solve(const double* f_hz, std::size_t count, TransferPoint* out) const;
    /// @brief Transfer functions at every frequency of a grid [Hz].
    std::vector<TransferPoint> solve(const std::vector<double>& f_hz) const;
    /// @brief The circular frequency the model uses for f [Hz] [rad/s].
    double omega_of(double f_hz) const noexcept;
    const VehicleModel& model() const noexcept { return model_; }

private:
    VehicleModel model_;
};

/// @brief The instruction-set version of the solve kernel every TransferSolver uses now:
/// "x86-64-v4" (AVX-512), "x86-64-v3" (AVX2, FMA), "x86-64" (SSE2), or "portable" on other
/// targets or with FR9DOF_MULTIVERSION=OFF (the best the CPU has, unless a test selected
/// one: the private switches of lib/detail/kernel.hpp).
FR9DOF_API std::string transfer_kernel_version();

/// @brief The right-hand side b(w) of eq. (18) for one input, per unit amplitude.
FR9DOF_API Vector9c input_vector(const VehicleModel& model, TrackInput input, double omega);

}  // namespace fr9dof
