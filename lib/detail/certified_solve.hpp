// Internal to the core: the transfer solve with a certified condition guard (issue 22),
// for callers that need to know only whether rcond reaches a threshold, not its estimate
// (a sweep's cases: no per-frequency rcond is written, only the singular flag and the
// ill-conditioned warning).
//
// The guard stays honest: at each frequency either a proven lower bound of the reciprocal
// 1-norm condition number of the factored Z(w) is at least kCertifyMargin * certify_rcond
// (lib/detail/lane_lu.hpp, lane_rcond_lower_bound), and then TransferPoint::rcond is that
// bound, or the point gets the Hager-Higham estimate exactly as TransferSolver::solve gives
// it. The estimate is a lower bound of ||Z^-1||_1, so its rcond is >= the true one >= the
// bound: a certified point would have passed both thresholds with the estimate too, and
// the margin (2) covers the rounding of the estimator's own solves (relative ~ n eps / rcond
// <= 9 * 1.1e-16 / 2e-14 = 0.05 at the singular threshold, less above it). The solutions
// (alignment, crosslevel) are bit for bit TransferSolver::solve's; so is every decision
// taken with thresholds <= certify_rcond (singular, ill-conditioned), and so is the rcond
// of every point the bound does not certify.
#pragma once

#include <complex>
#include <cstddef>

#include "fused_lanes.hpp"
#include "fr9dof/transfer.hpp"

namespace fr9dof::detail {

/// A point certifies when its bound is at least this times the threshold [-].
inline constexpr double kCertifyMargin = 2.0;

/// Whether the solve uses the arrowhead factorisation where the model has the structure.
/// Off: on the sample car the dense search takes a car-body row as some truck pivot in
/// most blocks, so most blocks factorise twice and the kernel was slower (BM_kernel_variant,
/// docs/performance.md); a variant that keeps body pivots out (multipliers up to 64) was
/// faster but moved run's outputs by up to 1e-9 relative. Tests run it through KernelPlan.
inline constexpr bool kArrowheadSolve = false;

/// How the kernel runs for one model: what rcond it certifies, whether the arrowhead
/// factorisation applies (the trucks' coupling blocks of M, C and K exactly zero).
struct KernelPlan {
    double certify_rcond = 0;  ///< 0: the estimate everywhere
    bool arrowhead = false;
};

/// @brief True when M, C and K have exactly zero front-truck/rear-truck blocks (rows 0-2 x
/// columns 3-5 and 3-5 x 0-2), the structure of every model build_model makes today; a
/// variant with truck-truck coupling gets the dense kernel.
bool has_arrowhead_structure(const VehicleModel& model);

/// @brief The plan of a model (the structure checked once). @throws Error when
/// certify_rcond is negative or not finite
KernelPlan plan_kernel(const VehicleModel& model, double certify_rcond);

/// @brief solve_certified with a plan made once for the solver's model.
void solve_certified(const TransferSolver& solver, const double* f_hz, std::size_t count,
                     const KernelPlan& plan, TransferPoint* out);

/// @brief TransferSolver::solve of f_hz[k], k < count, into out[k], the condition estimate
/// only where the bound does not certify rcond >= certify_rcond (there rcond is the bound).
/// certify_rcond = 0: the estimate everywhere (TransferSolver::solve itself).
void solve_certified(const TransferSolver& solver, const double* f_hz, std::size_t count,
                     double certify_rcond, TransferPoint* out);

/// The fused lane case of one model (fused_lanes.hpp): the kernel plan and the response
/// quantities' coefficients, made once.
struct FusedPlan {
    KernelPlan kernel;
    ResponseLanes response;
};

/// @brief plan_kernel and the ResponseEvaluator coefficients of a model.
FusedPlan plan_fused(const VehicleModel& model, double certify_rcond);

/// @brief The fused lane case: for each f_hz[k], k < count, in increasing k, what
///   solve_certified, then for a point that is not singular ResponseEvaluator::evaluate of
///   both inputs, psd_row (|q|^2 S for the 15 quantities, then S) and
///   TrapezoidAccumulator::add(f_hz[k], row) into `alignment` / `crosslevel`
/// compute, bit for bit, with no TransferPoint in between.
/// @param[in] s_alignment, s_crosslevel the temporal track PSDs at f_hz [unit^2/Hz]
/// @param[out] rcond, singular per point: TransferPoint::rcond and ::singular (1/0)
void solve_fused(const TransferSolver& solver, const FusedPlan& plan, const double* f_hz,
                 const double* s_alignment, const double* s_crosslevel, std::size_t count,
                 double* rcond, unsigned char* singular, PsdSums& alignment,
                 PsdSums& crosslevel);

/// The LU factors of Z(w) at up to kTransferBlock frequencies, in the layout of the kernel
/// version that made them (lanes of 8, 4 or 2): for solving more right-hand sides with one
/// factorisation per frequency (the exact sensitivities' 2 P solves per frequency, issue 25).
/// Made by factor_block; read by solve_block with the same kernel version selected.
struct BlockFactors {
    static constexpr std::size_t kBytes = 24576;  ///< >= the LU of 8 lanes in any version
    alignas(64) unsigned char storage[kBytes];
    int count = 0;         ///< frequencies factored
    const void* version = nullptr;  ///< the kernel version that made them
    bool singular[8] = {}; ///< a zero, infinite or NaN pivot at that frequency
};

/// @brief Factorises Z(omega[l]) = K - omega^2 M + j omega C of `model` for l < count <=
/// kTransferBlock with the lane kernel's LU (partial pivoting by |re| + |im|, the factors
/// TransferSolver::solve uses, dense). omega [rad/s] as TransferSolver::omega_of gives it.
/// @throws Error when count is not in [1, kTransferBlock]
void factor_block(const VehicleModel& model, const double* omega, int count, BlockFactors& out);

/// @brief Solves Z(omega[l]) x = b in place for `nrhs` right-hand sides at each factored
/// frequency: b[(l * nrhs + r) * 9 + i] is entry i of right-hand side r at frequency l,
/// l < f.count. Each solve does lane_solve_many's operations (the kernel's substitutions);
/// at a singular frequency the values are not meaningful (f.singular).
/// @throws Error when nrhs < 0 or the factors come from another kernel version
void solve_block(const BlockFactors& f, int nrhs, std::complex<double>* b);

/// @brief solve_block with the right-hand sides in the lanes' layout: the real part of entry i
/// of right-hand side r at frequency l is b[(i * 2 * nrhs + r) * kTransferBlock + l], its
/// imaginary part nrhs * kTransferBlock further on; every lane l < kTransferBlock is solved (lanes
/// at or beyond f.count with the last frequency's factors: give them finite values, e.g.
/// zeros). The substitutions are solve_block's, so are the solutions.
/// @throws Error when nrhs < 0 or the factors come from another kernel version
void solve_block_split(const BlockFactors& f, int nrhs, double* b);

}  // namespace fr9dof::detail
