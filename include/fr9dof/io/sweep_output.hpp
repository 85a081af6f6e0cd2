/// @file io/sweep_output.hpp
/// @brief The files of a parameter sweep (docs/batch.md), one case at a time so that a
/// sweep's output streams: cases.jsonl (one JSON object per line and case), summary.csv
/// (one row per case) and sweep.json (what was swept, the columns and their units).
/// Values are in the study's unit system; the axes' values as the config gives them.
///
/// Ride (the config's "ride" object, Study::ride, passed to the sweep as SweepOptions::ride):
/// cases.jsonl's lines get a "ride" member (per body point its name and per input
/// "alignment", "crosslevel", "combined" acceleration_rms [m/s^2], sperling_wz [-],
/// sperling_band_complete, iso2631_wd_rms [m/s^2], iso2631_band_complete; SI in every
/// unit system, as ride.json; [] for a failed case), summary.csv gets per point and input
/// the columns `<point>/<input>/acceleration_rms [m/s^2]`, `.../sperling_wz [-]`,
/// `.../sperling_band_complete`, `.../iso2631_wd_rms [m/s^2]`, `.../iso2631_band_complete`
/// after all others (10 significant digits, empty when not finite, all empty for a failed
/// case), and sweep.json a "ride" object (coherence, the points in the config's units).
/// Without a "ride" object every byte is as before.
#pragma once

#include <cstddef>
#include <string>

#include "fr9dof/export.hpp"
#include "fr9dof/io/study.hpp"
#include "fr9dof/sweep.hpp"

namespace fr9dof::io {

/// @brief The "format_version" of sweep.json: 2 since the RMS columns are named
/// <input>/<quantity>_rms, angles are "rad", summary.csv ends its lines with CRLF and the
/// speeds are rounded to 12 significant digits (docs/cli.md, "Conventions").
inline constexpr int kSweepFormatVersion = 2;

/// @brief One line of cases.jsonl for a case result (ends with "\n").
FR9DOF_IO_API std::string sweep_case_line(const Study& study, const SweepDefinition& sweep,
                                          const SweepCaseResult& result);

/// @brief The header row of summary.csv (RFC 4180: ends with "\r\n").
FR9DOF_IO_API std::string sweep_csv_header(const Study& study, const SweepDefinition& sweep);

/// @brief The summary.csv row of a case result (ends with "\r\n").
FR9DOF_IO_API std::string sweep_csv_row(const Study& study, const SweepDefinition& sweep,
                                        const SweepCaseResult& result);

/// @brief sweep.json: the sweep, its shard (0-based index of shard_count), the counts of the
/// finished run and the units of every column (ends with "\n").
FR9DOF_IO_API std::string sweep_description_json(const Study& study, const SweepDefinition& sweep,
                                                 const SweepSummary& summary,
                                                 std::size_t shard_index, std::size_t shard_count);

/// @brief The cases of one shard (index % shard_count == shard_index) of a sweep's
/// case_count(): what `fr9dof sweep`'s progress counts to.
FR9DOF_IO_API std::size_t shard_case_count(const SweepDefinition& sweep, std::size_t shard_index,
                                           std::size_t shard_count);

/// @brief The line `fr9dof sweep` prints when it is done (ends with "\n"): "sweep: 12 of 12
/// cases (shard 1/1), 400 frequencies, 2 threads, 1.25 s, 0 unstable, 0 failed -> OUTDIR".
/// @param[in] seconds the wall time of the run [s] @param[in] outdir the folder as given
FR9DOF_IO_API std::string sweep_summary_line(const Study& study, const SweepSummary& summary,
                                             std::size_t shard_index, std::size_t shard_count,
                                             double seconds, const std::string& outdir);

}  // namespace fr9dof::io
