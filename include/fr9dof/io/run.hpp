/// @file io/run.hpp
/// @brief The computation of `fr9dof run` and `fr9dof ride` on a study: every speed
/// analysed on its car, track spectra (constants and tables), grid and analysis options,
/// with a progress report for a long run. The files are render_run_outputs()'s (results.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "fr9dof/analysis.hpp"
#include "fr9dof/export.hpp"
#include "fr9dof/io/study.hpp"

namespace fr9dof::io {

/// @brief Called before each part of a long analysis: the speeds done once this part is
/// (`done`, 1 .. total) of `total`, and the last speed of the part [m/s].
using StudyProgress = std::function<void(std::size_t done, std::size_t total, double speed_m_per_s)>;

/// @brief analyse_speeds() at `speeds` [m/s] on the study's car, spectra, grid and analysis
/// options, on `threads` threads (0: std::thread::hardware_concurrency()). With `progress`,
/// in parts of 4 speeds per thread, each on every thread, `progress` called before each:
/// the results are bit for bit those of one call (each speed is computed alone).
/// @throws what analyse_speeds throws
FR9DOF_IO_API std::vector<SpeedResult> analyse_study(const Study& study,
                                                     const std::vector<double>& speeds,
                                                     unsigned threads,
                                                     const StudyProgress& progress = {});

}  // namespace fr9dof::io
