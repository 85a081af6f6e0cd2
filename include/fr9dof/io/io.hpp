/// @file io/io.hpp
/// @brief The I/O library of fr9dof in one include (target fr9dof::io,
/// `find_package(fr9dof COMPONENTS io)`): studies from JSON configs and FR9DOF decks, track
/// tables and profiles, the units and number texts of every output, every file `fr9dof run`,
/// `sweep`, `modes`, `critical-speed`, `ride`, `simulate` and `track-psd` write, the plots,
/// and the output folders they are written into.
#pragma once

#include "fr9dof/io/config.hpp"
#include "fr9dof/io/console.hpp"
#include "fr9dof/io/convert.hpp"
#include "fr9dof/io/creep.hpp"
#include "fr9dof/io/error.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/optimize.hpp"
#include "fr9dof/io/output_folder.hpp"
#include "fr9dof/io/plot.hpp"
#include "fr9dof/io/problems.hpp"
#include "fr9dof/io/results.hpp"
#include "fr9dof/io/ride.hpp"
#include "fr9dof/io/run.hpp"
#include "fr9dof/io/stability_output.hpp"
#include "fr9dof/io/study.hpp"
#include "fr9dof/io/sensitivity.hpp"
#include "fr9dof/io/simulate.hpp"
#include "fr9dof/io/sweep_output.hpp"
#include "fr9dof/io/time_history.hpp"
#include "fr9dof/io/track.hpp"
#include "fr9dof/io/track_profile.hpp"
#include "fr9dof/io/units.hpp"
