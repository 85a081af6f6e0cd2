// Internal to the core: analyse_speed with the work a caller does not need left out
// (issue 22). A sweep's case keeps the RMS values, cutoff shares, stability flag and
// warnings of its speed, not the per-frequency tables; without a ride object it need not
// fill them (memory flat in the number of frequencies), and it reads no rcond, so the
// guard may certify instead of estimating (certified_solve.hpp).
#pragma once

#include <vector>

#include "fr9dof/analysis.hpp"

namespace fr9dof::detail {

/// What analyse_speed_work computes besides the RMS values, shares, flag and warnings.
struct SpeedWork {
    /// Fill SpeedResult::alignment/crosslevel .transfer and .psd and SpeedResult::rcond;
    /// false: they are left empty (0 rows).
    bool tables = true;
    /// Certify rcond >= max(kSingularRcond, ill_conditioned_rcond) by a proven bound where
    /// it can and estimate elsewhere (then SpeedResult::rcond, if filled, holds the bound at
    /// certified points); false: the estimate everywhere, as analyse_speed.
    bool certify_guard = false;
    /// The fused lane case (fused_lanes.hpp) where no table is filled: the band's points
    /// without tables and the band check's outside ranges; false: the scalar path through
    /// TransferPoints (the same bits; kept for tests and benchmarks of the two paths).
    bool fused = true;
};

/// @brief analyse_speed(car, track, speed, f_hz, options, out) doing `work`; with
/// SpeedWork{} it is that function. Every result it keeps is bit for bit analyse_speed's.
void analyse_speed_work(const VehicleParams& car, const TrackSpectra& track, double speed,
                        const std::vector<double>& f_hz, const AnalysisOptions& options,
                        SpeedResult& out, const SpeedWork& work);

}  // namespace fr9dof::detail
