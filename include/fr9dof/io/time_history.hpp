/// @file io/time_history.hpp
/// @brief The files of `fr9dof simulate` (docs/cli.md "simulate"): time_history.csv and
/// simulate_rms.csv, from the time histories of fr9dof/time_domain.hpp, so that a program
/// embedding the library writes the same files as the CLI.
///
/// time_history.csv (CRLF): `time [s]`, the 15 quantities of quantity_names() as
/// `<quantity> [unit]` (angles in rad, the rest in the unit system's units), then
/// `alignment_axle_1 [ft|m]` and `crosslevel_axle_1 [rad]`, the track under the first
/// wheelset; one row per written sample. simulate_rms.csv (CRLF): `quantity,rms,
/// rms_standard_error,unit`, one row per quantity. Numbers are the shortest decimal that
/// round-trips (format_number(): 17 significant digits at most).
///
/// The rms is over the samples at t >= t0 (the transient cut off); its standard error is
/// by batch means: the samples after t0 split into B consecutive batches (sample k of the
/// n after t0 in batch min(B - 1, k B / n)), r_b the rms of batch b, and
/// SE = sqrt(sum_b (r_b - mean r)^2 / (B - 1) / B).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "fr9dof/matrix.hpp"
#include "fr9dof/response.hpp"
#include "fr9dof/units.hpp"

namespace fr9dof::io {

/// @brief The batches of simulate_rms.csv's standard error (`fr9dof simulate` uses 10).
inline constexpr int kSimulateRmsBatches = 10;

/// @brief The rms of each quantity after the transient and its batch-means standard error.
struct TimeHistoryRms {
    std::array<double, kQuantities> rms{};             ///< [SI unit of the quantity]
    std::array<double, kQuantities> standard_error{};  ///< [SI unit of the quantity]
    std::size_t first_sample = 0;  ///< index of the first sample at t >= t0
    std::size_t samples = 0;       ///< samples in the rms (rows - first_sample)
};

/// @brief The rms of every quantity over the samples at t >= `transient_s`, with the
/// batch-means standard error of the file header's formula.
/// @param[in] t_s sample times [s], increasing, n values
/// @param[in] quantities n x 15, the quantities of quantity_names() [SI: m, rad, N]
/// @param[in] transient_s t0 [s]: samples before it are left out
/// @param[in] batches B >= 2
/// @throws InvalidParameter when t_s and quantities differ in size, B < 2, or fewer than
/// 10 B samples lie at t >= t0
TimeHistoryRms time_history_rms(const std::vector<double>& t_s,
                                const Table<double, kQuantities>& quantities, double transient_s,
                                int batches = kSimulateRmsBatches);

/// @brief time_history.csv: every `every`-th sample (0, every, 2 every, ...) of the
/// time histories, in `system`.
/// @param[in] t_s sample times [s], n values
/// @param[in] quantities n x 15, the quantities of quantity_names() [SI: m, rad, N]
/// @param[in] alignment_m the alignment under axle 1 at each sample [m], n values
/// @param[in] crosslevel_rad the crosslevel under axle 1 at each sample [rad], n values
/// @param[in] system the unit system of the file (ft and lb, or m and N)
/// @param[in] every >= 1: write every n-th sample [-]
/// @throws InvalidParameter when the sizes differ or every is 0
std::string render_time_history_csv(const std::vector<double>& t_s,
                                    const Table<double, kQuantities>& quantities,
                                    const std::vector<double>& alignment_m,
                                    const std::vector<double>& crosslevel_rad,
                                    UnitSystem system, std::size_t every = 1);

/// @brief simulate_rms.csv: per quantity its rms and standard error, in `system`.
/// @param[in] rms the statistics [SI], e.g. from time_history_rms()
/// @param[in] system the unit system of the file
std::string render_simulate_rms_csv(const TimeHistoryRms& rms, UnitSystem system);

/// @brief The unit of quantity q in these files: "rad" for the angles (dimensionless
/// quantities), else the unit label of its dimension in `system` ("ft", "lb", "m", "N").
std::string time_history_unit(int quantity, UnitSystem system);

}  // namespace fr9dof::io
