// Internal to the core: the fused lane case (issue 22). For the work that keeps no
// per-frequency table (a sweep's cases, the band check's outside ranges of every analysis),
// the 15 response quantities of both inputs, |q|^2 S and the PSD rows are computed in the
// SIMD lanes of the transfer kernel (lib/transfer.cpp) and handed straight to the trapezoid
// accumulators: no TransferPoint, no QuantityVector in between.
//
// Bit for bit: each lane does ResponseEvaluator::evaluate's and psd_row's operations in
// their order, and the rows go to TrapezoidAccumulator::add in frequency order. The scalar
// code runs in the baseline x86-64 build (no FMA instruction, so nothing is contracted);
// lib/fused_lanes.cpp, which holds the lane version for every instruction set, is compiled
// with -ffp-contract=off (CMakeLists.txt) so that its AVX2/AVX-512 versions do not fuse a
// product into an addition either.
#pragma once

#include <array>

#include "lane_lu.hpp"
#include "fr9dof/analysis.hpp"
#include "fr9dof/integrator.hpp"
#include "fr9dof/transfer.hpp"

namespace fr9dof::detail {

/// The frequency-independent coefficients of ResponseEvaluator (lib/response.cpp), the
/// same values, in a form the lanes read.
struct ResponseLanes {
    struct Axle {
        double a_x, bx_per_w, a_t, bt_per_w, a_w, bw_per_w;  ///< force coefficients
        double static_alignment, static_crosslevel;          ///< FR9DOF's TERM44 [D5]
    };
    std::array<Axle, 4> axle{};
    double wc = 0, t65 = 0, h2 = 0, g = 0;  ///< W_c [N], I_roll/W_c [m s^2], h [m], g [m/s^2]
    bool complex_product = true;
};

/// @brief ResponseEvaluator(model)'s coefficients (defined in lib/response.cpp).
ResponseLanes response_lanes(const VehicleModel& model);

/// Trapezoid sums of one input's PSD columns (the 15 quantities, then the track input).
using PsdSums = TrapezoidAccumulator<kSpectra>;

/// One block of count <= W lanes after the solve: what the post step reads besides the
/// solutions.
struct FusedBlock {
    const double* w;             ///< omega [rad/s] of each lane
    const double* f_hz;          ///< the frequency [Hz] each row is added at
    const double* s_alignment;   ///< temporal track PSDs at f_hz
    const double* s_crosslevel;
    const unsigned char* skip;   ///< nonzero: the lane is singular, its row is not added
    int count;
};

/// Points per call of the fused kernel: a multiple of kTransferBlock, so that its lane
/// groups are those of TransferSolver::solve on the same grid.
inline constexpr int kFusedChunk = 256;
static_assert(kFusedChunk % kTransferBlock == 0, "whole blocks per chunk");

/// One call of the fused kernel: count <= kFusedChunk points.
struct FusedChunk {
    const double* f_hz;          ///< [Hz], where the rows are added
    const double* w;             ///< omega [rad/s] (TransferSolver::omega_of)
    const double* s_alignment;   ///< temporal track PSDs at f_hz
    const double* s_crosslevel;
    int count;
    double* rcond;               ///< out: rcond of each point (certified_solve.hpp)
    unsigned char* singular;     ///< out: 1 where TransferPoint::singular would be set
    PsdSums* alignment;          ///< the rows of the points that are not singular go here
    PsdSums* crosslevel;
};

/// @brief The 15 quantities of both inputs from the solutions xa, xc (lanes 0..count-1),
/// |q|^2 S, and each row added to `alignment` / `crosslevel` in lane order unless skipped:
/// bit for bit ResponseEvaluator::evaluate, psd_row and add of each point.
void fused_post_portable(const ResponseLanes& r, const Lanes<2>::LaneVec& xa,
                         const Lanes<2>::LaneVec& xc, const FusedBlock& b, PsdSums& alignment,
                         PsdSums& crosslevel);
#if FR9DOF_HAVE_KERNEL_VERSIONS
void fused_post_v3(const ResponseLanes& r, const Lanes<4>::LaneVec& xa,
                   const Lanes<4>::LaneVec& xc, const FusedBlock& b, PsdSums& alignment,
                   PsdSums& crosslevel);
void fused_post_v4(const ResponseLanes& r, const Lanes<8>::LaneVec& xa,
                   const Lanes<8>::LaneVec& xc, const FusedBlock& b, PsdSums& alignment,
                   PsdSums& crosslevel);
#endif

}  // namespace fr9dof::detail
