/// @file io/plot.hpp
/// @brief The SVG plots a program can draw, each a function over result structs (one SVG
/// engine behind them all, hand-written: no plotting library). The plots of a run
/// (rms_vs_speed.svg, psd_*.svg, transfer_*.svg) are render_run_outputs()' and
/// render_plots_from_results()' (io/results.hpp); the ride PSD plots render_ride_outputs()'
/// (io/ride.hpp). docs/cli.md lists every plot.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/io/stability_output.hpp"
#include "fr9dof/io/study.hpp"
#include "fr9dof/stability.hpp"
#include "fr9dof/units.hpp"

namespace fr9dof::io {

/// @brief One panel of a time-history plot: a quantity over time.
struct TimePanel {
    std::string title;      ///< e.g. "Car body roll"
    std::string y_label;    ///< with its unit, e.g. "car_body_roll [rad]"
    std::vector<double> y;  ///< values at the plot's times, in the label's unit
};

/// @brief Time histories as SVG: the panels in a grid of 2 columns, linear axes, time [s]
/// below, one legend entry `curve_label`. Records of more than 4000 samples are drawn as the
/// minimum and maximum of each of 2000 buckets (the envelope; no peak lost). With
/// `transient_s` > 0 [s] the start t < transient_s is shaded and labelled "start-up
/// transient", and each panel's scale is set by the samples after it (the transient's
/// larger values run off the panel's edge instead of flattening the rest).
FR9DOF_IO_API std::string render_time_history_svg(
    const std::string& title, const std::string& subtitle, const std::string& curve_label,
    const std::vector<double>& t_s, const std::vector<TimePanel>& panels, double transient_s = 0);

/// @brief The title of a response quantity in plots: "Car body lateral displacement" for
/// car_body_lateral, "Lateral contact force, axle 1" for axle_1_lateral_force.
FR9DOF_IO_API std::string quantity_title(std::string_view quantity_name);

/// @brief One curve of a track plot: x [rad/m], y [SI], a label and a dash (SVG
/// stroke-dasharray, "" solid).
struct TrackCurve {
    std::string label;
    std::vector<double> x, y;
    std::string color = "#1f77b4";
    std::string dash;
};

/// @brief A log-log SVG of the alignment and crosslevel spatial PSDs (two panels), x in
/// rad per length unit of `system`, y in the PSD unit of `system`.
FR9DOF_IO_API std::string render_track_psd_svg(const std::string& title,
                                               const std::vector<TrackCurve>& alignment,
                                               const std::vector<TrackCurve>& crosslevel,
                                               UnitSystem system);

/// @brief The plot of `fr9dof critical-speed --plot`: two panels sharing the speed axis
/// (request.from .. request.to, study units), the damping ratio [-] and the damped
/// frequency [Hz] of the tracked oscillatory modes whose damping ratio falls below 0.5 in
/// the range, the one that goes unstable heavier and first in the legend; the zero-damping
/// line and the critical speed (dashed) when one was found. Titled with the study's label
/// and the formulation of `options`.
FR9DOF_IO_API std::string render_critical_speed_svg(const Study& study, const ModelOptions& options,
                                                    const CriticalSpeedResult& result,
                                                    const CriticalSpeedRequest& request);

}  // namespace fr9dof::io
