/// @file io/io.hpp
/// @brief The I/O library of fr9dof in one include (target fr9dof::io,
/// `find_package(fr9dof COMPONENTS io)`): studies from JSON configs and FR9DOF decks, and
/// every file `fr9dof run`, `sweep`, `modes` and `critical-speed` write, and the output
/// folders they are written into.
#pragma once

#include "fr9dof/io/config.hpp"
#include "fr9dof/io/creep.hpp"
#include "fr9dof/io/error.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/output_folder.hpp"
#include "fr9dof/io/results.hpp"
#include "fr9dof/io/ride.hpp"
#include "fr9dof/io/stability_output.hpp"
#include "fr9dof/io/study.hpp"
#include "fr9dof/io/sweep_output.hpp"
#include "fr9dof/io/time_history.hpp"
