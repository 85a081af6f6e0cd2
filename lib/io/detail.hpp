// Internal interface of the I/O library (lib/io/*.cpp, the fuzz targets and the tests that
// reach inside it). Not installed: nlohmann::json appears here and nowhere public.
//
// Limits that every input obeys are public (fr9dof/io/study.hpp); the JSON parser's own
// limits are below.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/config.hpp"
#include "fr9dof/io/error.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/results.hpp"
#include "fr9dof/io/study.hpp"

namespace fr9dof::io::detail {

inline constexpr int kMaxJsonDepth = 64;                         ///< nesting of JSON values
inline constexpr std::size_t kMaxJsonObjectMembers = 10'000;     ///< members of one object
inline constexpr std::size_t kMaxJsonArrayElements = 1'000'000;  ///< elements of one array

// ------------------------------------------------------------------------------------------
// Parameters as seen by files (the leaves are public: fr9dof/io/study.hpp).

/// The leaf a library ParameterProblem::field names ("front_suspension.lateral_stiffness",
/// "wheel_rail.axles[0].conicity", a JSON path or an FR9DOF symbol), or nullptr.
const ParameterLeaf* find_leaf_for_problem(std::string_view field);

/// The dimension of a parameter_fields() or track_fields() path ("car_body/mass",
/// "track/alignment_constant"), or nothing for an unknown path.
std::optional<Dimension> parameter_dimension(std::string_view path);

/// Sets every parameter to NaN (so that problems() reports what was never set).
void set_all_parameters_nan(Study& c);

// ------------------------------------------------------------------------------------------
// Rules shared by configs and decks. Each issue names the item it belongs to ("from", "to",
// "step"; "fstart_hz", "points_per_decade", "fstop_hz", ...) and a message without location.

struct ItemIssue {
    std::string item;
    std::string message;
};

/// Expands an inclusive speed range from..to step `step` [input units] into `speeds`.
std::vector<ItemIssue> expand_speed_range(double from, double to, double step,
                                          std::vector<double>& speeds);

/// FR9DOF's grid (fstart_hz, points_per_decade, fstop_hz) into `f_hz` with every check.
std::vector<ItemIssue> build_fr9dof_grid(double fstart_hz, double points_per_decade,
                                         double fstop_hz, std::vector<double>& f_hz);

/// Plausibility of the values for the unit system (warnings, not errors). `where` gives the
/// location prefix of a leaf ("FILE: /car_body/mass" or "FILE:LINE:COL"); `hint` ends each
/// message (e.g. "is \"unit_system\": \"US\" right?").
void add_unit_plausibility_warnings(Study& c,
                                    const std::function<std::string(const ParameterLeaf&)>& where,
                                    const std::string& hint);


// ------------------------------------------------------------------------------------------
// The "sweep" object of a config (sweep_config.cpp).

/// Reads the "sweep" value of a config into a typed, SI sweep. `study` gives the unit system
/// and the default speeds. @throws IoError (65) at the first problem, with its JSON pointer
SweepSpec read_sweep(const nlohmann::json& sweep, const Study& study, const std::string& name);

/// Every rule a typed sweep breaks for the study's parameters (fr9dof::sweep_problems),
/// located at "/sweep" of `name`; empty when the sweep is good.
std::vector<IoError> sweep_errors(const Study& study, const std::string& name);

/// The "sweep" object of a config for a typed sweep, in `system` units.
nlohmann::json sweep_to_json(const SweepSpec& sweep, UnitSystem system);

// ------------------------------------------------------------------------------------------
// Text helpers.

struct TextPosition {
    std::size_t line = 1;    ///< 1-based
    std::size_t column = 1;  ///< 1-based, in characters (UTF-8 code points; a tab counts 1)
};
TextPosition position_of(std::string_view text, std::size_t byte_offset);

/// Byte offset of the first invalid UTF-8 sequence, or npos.
std::size_t find_invalid_utf8(std::string_view text);

/// Optimal string alignment distance (Levenshtein with transpositions).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// " (did you mean 'x'?)" for the closest candidate, or "" when none is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

/// A token for messages: printable ASCII kept, other bytes as \xNN, cut after 40 characters.
std::string printable(std::string_view token);

/// from_si(si), replaced by the shortest decimal whose to_si() gives back `si` exactly, so
/// that configs written by convert read back to the very same SI values.
double clean_from_si(double si, Dimension dim, UnitSystem system);

/// A number as JSON: an integer when it is one (below 1e15), else a double.
nlohmann::json json_number(double v);

/// A JSON config as text: fixed key order (unit_system, label, ..., parameter groups),
/// arrays of numbers on one line. Ends with a newline.
std::string dump_config_json(const nlohmann::json& config);

/// The JSON form of a Study (in its unit system), as write_config() prints it.
nlohmann::json to_json_config(const Study& config);

// ------------------------------------------------------------------------------------------
// The output and plot wings' internals: their own private headers.

}  // namespace fr9dof::io::detail

#include "output/output_detail.hpp"
#include "plot/plot_detail.hpp"

namespace fr9dof::io::detail {

/// Parses a JSON text, locating a syntax error as FILE:LINE:COL. @throws IoError 65
nlohmann::json parse_json_text(std::string_view text, const std::string& name);

}  // namespace fr9dof::io::detail
