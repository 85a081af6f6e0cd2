/// @file io/track.hpp
/// @brief Track files: PSD tables (docs/cli.md "Track PSD tables") and measured or
/// synthesized profiles (docs/cli.md "Track profiles"), CSV with the units in the header.
///
/// PSD table: a header `spatial_frequency [U]` (U = rad/m, cycles/m, rad/ft, cycles/ft) or
/// `wavelength [m|ft]`, then PSD columns `alignment_psd [L^2/(rad/L)|L^2/(cycles/L)]`,
/// `crosslevel_psd [rad^2/(rad/L)|rad^2/(cycles/L)]` (or one column `psd [...]` of either
/// kind), L = m or ft, the same L throughout (mixed units are an error). Values one-sided
/// unless the config says "sided": "two". Lines starting with '#' and blank lines are skipped.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/io/study.hpp"
#include "fr9dof/track_table.hpp"
#include "fr9dof/units.hpp"

namespace fr9dof::io {

/// @brief Parses a PSD table CSV for one input into SI (tails `error`; one-sided as written).
/// @param[in] text the file's text @param[in] name the file name for messages
/// @throws IoErrors (65) with FILE:LINE:COL, the value as written and the rule broken
PsdTable parse_psd_table_csv(std::string_view text, const std::string& name, TrackInput input);
/// @brief Reads and parses a PSD table CSV (IoError 66 when it cannot be read).
PsdTable read_psd_table_csv(const std::filesystem::path& file, TrackInput input);

/// @brief A PSD table CSV: `spatial_frequency [rad/m|rad/ft]`, `alignment_psd [...]`,
/// `crosslevel_psd [...]` in `system`, CRLF line ends. @param[in] omega [rad/m]
/// @param[in] alignment [m^2/(rad/m)] @param[in] crosslevel [rad^2/(rad/m)], same size
std::string render_psd_table_csv(const std::vector<double>& omega,
                                 const std::vector<double>& alignment,
                                 const std::vector<double>& crosslevel, UnitSystem system);

/// @brief A track profile: alignment and crosslevel along the track, SI.
struct TrackProfileData {
    std::vector<double> distance;    ///< s [m], strictly increasing, evenly spaced
    std::vector<double> alignment;   ///< y_a(s) [m]
    std::vector<double> crosslevel;  ///< phi(s) [rad]
    UnitSystem unit_system = UnitSystem::SI;  ///< of the file it was read from
};

/// @brief Parses a profile CSV: header `distance [m|ft]`, `alignment [m|ft|in|mm]`,
/// `crosslevel [rad]`, one row per sample, evenly spaced (relative 1e-6 of the step).
/// @throws IoErrors (65) located FILE:LINE:COL
TrackProfileData parse_profile_csv(std::string_view text, const std::string& name);
/// @brief Reads and parses a profile CSV (IoError 66 when it cannot be read).
TrackProfileData read_profile_csv(const std::filesystem::path& file);
/// @brief The profile as CSV in `system` (distance and alignment in m or ft), CRLF.
std::string render_profile_csv(const TrackProfileData& profile, UnitSystem system);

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
std::string render_time_history_svg(const std::string& title, const std::string& subtitle,
                                    const std::string& curve_label, const std::vector<double>& t_s,
                                    const std::vector<TimePanel>& panels, double transient_s = 0);

/// @brief The title of a response quantity in plots: "Car body lateral displacement" for
/// car_body_lateral, "Lateral contact force, axle 1" for axle_1_lateral_force.
std::string quantity_title(std::string_view quantity_name);

}  // namespace fr9dof::io

namespace fr9dof::io {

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
std::string render_track_psd_svg(const std::string& title, const std::vector<TrackCurve>& alignment,
                                 const std::vector<TrackCurve>& crosslevel, UnitSystem system);

}  // namespace fr9dof::io
