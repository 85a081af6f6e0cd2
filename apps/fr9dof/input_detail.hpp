// Internal interface of the input side of the CLI (config.cpp, deck.cpp, cmd_validate.cpp,
// cmd_convert.cpp, the fuzz targets and tests/cli_input.test.cpp). Not installed.
//
// Limits that every input obeys (docs/reliability.md): files up to kMaxInputBytes, at most
// kMaxSpeeds speeds, kMaxGridPoints frequencies, kMaxEvaluations speed x frequency pairs.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"

namespace fr9dof::cli::detail {

/// The two input formats.
enum class InputKind { json, deck };

inline constexpr std::size_t kMaxInputBytes = 16u << 20;         ///< 16 MiB per input file
inline constexpr std::size_t kMaxSpeeds = 10'000;                ///< speeds of one study
inline constexpr std::size_t kMaxGridPoints = 100'000;           ///< frequencies of one grid
inline constexpr std::size_t kMaxEvaluations = 2'000'000;        ///< speeds x frequencies
inline constexpr int kMaxJsonDepth = 64;                         ///< nesting of JSON values
inline constexpr std::size_t kMaxJsonObjectMembers = 10'000;     ///< members of one object
inline constexpr std::size_t kMaxJsonArrayElements = 1'000'000;  ///< elements of one array
inline constexpr std::size_t kMaxLabelLength = 80;               ///< FR9DOF's 20A4 label card

/// .json (any case) -> json, anything else -> deck.
InputKind input_kind_for(const std::filesystem::path& file);

/// Reads a whole input file. @throws CliError 66 (missing, unreadable, a folder), 65 (too large)
std::string read_input_file(const std::filesystem::path& file);

/// Parses the bytes of a config or deck; `name` is the file name used in messages.
/// The in-memory entry point of load_run_config (fuzz targets and tests use it).
/// @throws CliErrors (65) listing every problem found
RunConfig load_run_config_from_string(std::string_view text, const std::string& name,
                                      InputKind kind);

RunConfig load_json_config(std::string_view text, const std::string& name);
RunConfig load_deck(std::string_view text, const std::string& name);

// ------------------------------------------------------------------------------------------
// Parameters as seen by files: one leaf per scalar of parameter_fields() and track_fields().

struct ParameterLeaf {
    std::string pointer;                ///< JSON pointer, e.g. "/wheel_rail/axles/0/conicity"
    std::vector<std::string> segments;  ///< pointer segments (array positions 0-based)
    std::string_view symbol;            ///< FR9DOF symbol, e.g. "ALAM11"
    std::string_view description;       ///< FR9DOF description
    Dimension dimension = Dimension::dimensionless;
    const ParameterField* vehicle = nullptr;  ///< exactly one of vehicle / track is set
    const TrackField* track = nullptr;

    double get(const RunConfig& c) const;
    void set(RunConfig& c, double value_si) const;
    /// Address of the field inside `c` (to match the deck's card table to the library's).
    const double* address(const RunConfig& c) const;
};

/// Vehicle leaves (parameter_fields() order) then track leaves (track_fields() order).
const std::vector<ParameterLeaf>& parameter_leaves();

/// The leaf a library ParameterProblem::field names ("front_suspension.lateral_stiffness",
/// "wheel_rail.axles[0].conicity", a JSON path or an FR9DOF symbol), or nullptr.
const ParameterLeaf* find_leaf_for_problem(std::string_view field);

/// Sets every parameter to NaN (so that problems() reports what was never set).
void set_all_parameters_nan(RunConfig& c);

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
void add_unit_plausibility_warnings(RunConfig& c,
                                    const std::function<std::string(const ParameterLeaf&)>& where,
                                    const std::string& hint);

/// The common checks of a finished RunConfig that concern several items (speeds x grid).
std::string check_evaluation_count(std::size_t speeds, std::size_t frequencies);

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

/// Shortest decimal that round-trips (fmt's "{}"), e.g. "1102", "3.81e+06", "1.104e-07".
std::string format_number(double v);

/// from_si(si), replaced by the shortest decimal whose to_si() gives back `si` exactly, so
/// that configs written by convert read back to the very same SI values.
double clean_from_si(double si, Dimension dim, UnitSystem system);

/// Lower-case "us"/"si" names for messages, with their units: "US (slug, ft, lb, s, rad)".
std::string describe_unit_system(UnitSystem s);

/// A JSON config as text: fixed key order (unit_system, label, ..., parameter groups),
/// arrays of numbers on one line. Ends with a newline.
std::string dump_config_json(const nlohmann::json& config);

}  // namespace fr9dof::cli::detail
