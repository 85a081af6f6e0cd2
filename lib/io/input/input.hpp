// Private to the I/O library: the input wing (lib/io/input/) — text utilities (text.cpp),
// parameter rules (rules.cpp), the one JSON reader (json_reader.hpp), the config reader and
// writer, the deck, sweeps, creep forms and track tables. Not installed.
//
// Rooms and who calls whom (no circle): text and rules are leaves; config_reader,
// config_writer, deck_reader, deck_writer, sweep_config, creep_config and track_table use
// them; load.cpp dispatches to the config and deck readers.
#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/config.hpp"
#include "fr9dof/io/error.hpp"
#include "fr9dof/io/format.hpp"
#include "fr9dof/io/study.hpp"

namespace fr9dof::io::detail {

/// One item of a collect-all reader (sweeps, "optimize"): runs `read_item`; the first problem
/// it throws is appended to `errors` and false returned, so the reader goes on to the next item.
template <class F>
bool attempt(std::vector<IoError>& errors, F&& read_item) {
    try {
        std::forward<F>(read_item)();
        return true;
    } catch (const IoError& e) {
        errors.push_back(e);
        return false;
    }
}

inline constexpr int kMaxJsonDepth = 64;                         ///< nesting of JSON values
inline constexpr std::size_t kMaxJsonObjectMembers = 10'000;     ///< members of one object
inline constexpr std::size_t kMaxJsonArrayElements = 1'000'000;  ///< elements of one array

// ------------------------------------------------------------------------------------------
// Parameters as seen by files (the leaves are public: fr9dof/io/study.hpp).

/// The dimension of a parameter_fields() or track_fields() path ("car_body/mass",
/// "track/alignment_constant"), or nothing for an unknown path.
std::optional<Dimension> parameter_dimension(std::string_view path);

/// Sets every parameter to NaN (so that problems() reports what was never set).
void set_all_parameters_nan(Study& c);

// ------------------------------------------------------------------------------------------
// Core problems (problems.cpp): the one path from the core's ParameterProblems to located
// errors, for configs, decks, sweeps, "optimize" and the Python module.

/// A data error (65) at a JSON value: "FILE: /json/pointer", or "FILE" for an empty pointer
/// (the whole file). Every JSON reader of the wing locates its errors with it.
IoError pointer_error(const std::string& file, const std::string& pointer,
                      const std::string& message);

/// The leaf whose parameter_fields() or track_fields() path is `path`, whole
/// ("front_suspension/lateral_stiffness", "wheel_rail/axles/0/conicity",
/// "track/alignment_constant"), or nullptr: the path a core problem names its field by.
const ParameterLeaf* problem_leaf(std::string_view path);

/// The rules a study's car and track constants break: VehicleParams::problems(), then
/// TrackPsdParams::problems().
std::vector<ParameterProblem> study_parameter_problems(const Study& study);

/// A problem's value [SI] in `system`, as messages show it: the shortest decimal that
/// converts back to the very SI value (clean_from_si, format_number).
std::string problem_value(const ParameterProblem& p, const ParameterLeaf& leaf,
                          UnitSystem system);

/// "value V RULE": a problem's message where its place names the parameter.
std::string problem_message(std::string_view value, std::string_view rule);

/// A problem whose path names no leaf, at `file`: "FIELD: value V [SI] RULE".
IoError unlocated_problem(const ParameterProblem& p, const std::string& file);

/// The error of a problem at its leaf (a pointer, a deck card), or nothing to leave it out
/// (its value was refused already).
using LocateProblem =
    std::function<std::optional<IoError>(const ParameterProblem&, const ParameterLeaf&)>;

/// Every rule the study's car and track constants break (study_parameter_problems()), in
/// order: a problem of a leaf where `locate` puts it, a problem of no leaf at `file`
/// (unlocated_problem) when `say_unlocated`.
/// (io::parameter_errors() is this with every problem at its pointer.)
std::vector<IoError> located_parameter_errors(const Study& study, const std::string& file,
                                              bool say_unlocated, const LocateProblem& locate);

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
// The "optimize" object of a config (optimize_config.cpp).

/// Reads the "optimize" value of a config (after its parameters, speeds and grid) into a
/// typed, SI spec checked against fr9dof::OptimizeProblem::problems(). Every problem is
/// appended to `errors`, located at its JSON pointer; nothing is returned when there is one.
std::optional<OptimizeSpec> read_optimize(const nlohmann::ordered_json& optimize,
                                          const Study& study, const std::string& name,
                                          std::vector<IoError>& errors);

/// The "optimize" object of a config for a typed spec, in `system` units.
nlohmann::json optimize_to_json(const OptimizeSpec& spec, UnitSystem system);

// ------------------------------------------------------------------------------------------
// Text helpers (text.cpp).

/// `s` with its first letter in lower case (messages quote strerror and exceptions).
std::string lower_first(std::string s);

/// Whether a byte continues a UTF-8 sequence (10xxxxxx): code points are the other bytes.
bool is_continuation_byte(unsigned char c);

/// Whether `s` is a non-empty run of decimal digits (an array position of a pointer).
bool all_digits(std::string_view s);

/// Whether `s` is, whole, a number in JSON's form (RFC 8259: an optional '-', digits without
/// a leading zero, an optional fraction and exponent): the one rule of numbers in CSV
/// tables, as in configs.
bool is_json_number(std::string_view s);

/// The segments of a path or pointer split at '/', '.', '[' and ']'.
std::vector<std::string> split_path(std::string_view path);

/// The first `count` parts joined by `sep`.
std::string join(const std::vector<std::string>& parts, std::size_t count, char sep = '/');

/// A JSON pointer token: '~' as "~0", '/' as "~1".
std::string escape_pointer_token(std::string_view token);
/// A key as a message shows it in its JSON pointer: escaped, and a key longer than 64 bytes
/// cut to its first 40 and "..." (an unknown key of megabytes is named, not echoed).
std::string shown_pointer_token(std::string_view token);

/// `s` in upper case (ASCII).
std::string upper(std::string_view s);

struct TextPosition {
    std::size_t line = 1;    ///< 1-based
    std::size_t column = 1;  ///< 1-based, in characters (UTF-8 code points; a tab counts 1)
};
TextPosition position_of(std::string_view text, std::size_t byte_offset);

/// Byte offset of the first invalid UTF-8 sequence, or npos.
std::size_t find_invalid_utf8(std::string_view text);

/// Optimal string alignment distance (Levenshtein with transpositions).
std::size_t edit_distance(std::string_view a, std::string_view b);

// did_you_mean(): public, fr9dof/io/error.hpp (the CLI's usage errors use it too).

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
// The tables the config reader and writer share (rules.cpp).

/// The tree of parameter groups built from the leaves' pointers.
struct ParamNode {
    std::vector<std::pair<std::string, ParamNode>> members;
    bool is_array = false;
    const ParameterLeaf* leaf = nullptr;

    ParamNode* child(const std::string& name) {
        for (auto& m : members)
            if (m.first == name) return &m.second;
        return nullptr;
    }
    const ParamNode* child(const std::string& name) const {
        return const_cast<ParamNode*>(this)->child(name);
    }
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& m : members) out.push_back(m.first);
        return out;
    }
    void collect_leaves(std::vector<const ParameterLeaf*>& out) const {
        if (leaf != nullptr) out.push_back(leaf);
        for (const auto& m : members) m.second.collect_leaves(out);
    }
};

/// The tree of parameter groups of parameter_leaves(), arrays marked.
const ParamNode& parameter_tree();

/// The corrections' config keys: the library's single table (D1..D9).
const std::vector<fr9dof::CorrectionField>& correction_table();

/// The boolean outputs of a config, by key; "transfer" (unset = by the number of speeds) and
/// "extended" (default false, written back only when true) are read and written beside these.
extern const char* const kOutputKeys[5];
extern bool OutputSelection::*const kOutputMembers[5];

/// A formulation's name in any case, as decks and model_options_with_override() take it:
/// fr9dof::formulation_from_string() (the one parser) of the name in lower case; nothing for
/// any other string (the caller refuses it, located).
std::optional<Formulation> parse_formulation(std::string_view name);

// ------------------------------------------------------------------------------------------
// The deck (deck_reader.cpp, deck_writer.cpp) has no other entry than fr9dof/io/config.hpp.

// ------------------------------------------------------------------------------------------
// results.json for `fr9dof plot` (results_reader.cpp): read by the one JSON reader, what the
// plot wing draws (PlotData: plot/plot_detail.hpp).

struct PlotData;

/// The plot data of the results.json text of file `name`. Each run's unit system and
/// formulation (its own, or the file's for a results.json before format version 2) must be
/// the same: a file merged from runs in US and SI units, or of both formulations, is
/// refused, not drawn on wrong axes.
/// @throws IoError (65) located FILE:LINE:COL for a syntax error (the parser's words),
/// FILE: /pointer when a key the plots need is missing or wrong; IoErrors for several
/// problems (duplicate keys)
PlotData read_results_json(std::string_view text, const std::string& name);

}  // namespace fr9dof::io::detail
