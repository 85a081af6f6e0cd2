// Shared interface of the fr9dof CLI (apps/fr9dof). No physics here: the CLI reads
// configs and decks into library structs, calls the library, and writes files.
//
// Ownership of the files of apps/fr9dof (one engineer each, keep to your files):
//   main.cpp, cli.hpp             : wiring (register_* calls), exit codes
//   config.cpp, deck.cpp, cmd_validate.cpp, cmd_convert.cpp : input side (load_run_config, ...)
//   cmd_run.cpp, report.cpp, csv.cpp, svg_plot.cpp, results_json.cpp, atomic_file.cpp,
//   cmd_plot.cpp                  : output side (write_run_outputs, ...)
//   cmd_modes.cpp, cmd_critical_speed.cpp : stability commands
//   cmd_sweep.cpp                 : sweep command
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fr9dof/fr9dof.hpp"

namespace CLI {
class App;
}

namespace fr9dof::cli {

/// sysexits(3) codes used by the CLI.
enum ExitCode : int {
    ok = 0,
    usage = 64,        // EX_USAGE: bad command line
    data_error = 65,   // EX_DATAERR: bad config, deck or parameter values
    no_input = 66,     // EX_NOINPUT: input file missing or unreadable
    software = 70,     // EX_SOFTWARE: internal error
    cant_create = 73,  // EX_CANTCREAT: cannot create an output file or folder
    io_error = 74,     // EX_IOERR: error while writing
};

/// An error the CLI reports as "fr9dof: <where>: <message>" and exits with `code`.
/// `where` is "FILE:LINE:COL", "FILE: /json/pointer" or just "FILE" (may be empty).
class CliError : public std::runtime_error {
public:
    CliError(ExitCode code, std::string where, const std::string& message)
        : std::runtime_error(message), code_(code), where_(std::move(where)) {}
    ExitCode code() const noexcept { return code_; }
    const std::string& where() const noexcept { return where_; }
    /// The full line without the "fr9dof: " prefix.
    std::string located() const { return where_.empty() ? what() : where_ + ": " + what(); }

private:
    ExitCode code_;
    std::string where_;
};

/// Several data errors found at once (validate reports all of them); code 65.
class CliErrors : public std::runtime_error {
public:
    explicit CliErrors(std::vector<CliError> errors)
        : std::runtime_error("invalid input"), errors_(std::move(errors)) {}
    const std::vector<CliError>& errors() const noexcept { return errors_; }

private:
    std::vector<CliError> errors_;
};

/// How the frequency grid was specified (echoed in reports and results.json).
struct GridSpec {
    std::string kind = "fr9dof";  // "fr9dof" | "log" | "linear" | "list"
    double fstart_hz = 0.1, fstop_hz = 20.0;
    int points_per_decade = 40;   // fr9dof kind
    std::size_t points = 0;       // log / linear kinds
};

/// Which outputs `run` writes.
struct OutputSelection {
    bool report = true;      // report.txt
    bool csv = true;         // per speed and input CSV tables
    bool plots = true;       // SVG plots
    bool results_json = true;
};

/// A study as read from a JSON config or an FR9DOF deck. Physics values are SI.
struct RunConfig {
    std::filesystem::path source;      // the file it was read from
    std::string source_kind;           // "json" | "deck"
    std::string label;                 // FR9DOF card 4 / "label"
    UnitSystem unit_system = UnitSystem::US;  // the unit system of the input (outputs use it too)
    VehicleParams vehicle{};           // [SI]
    TrackPsdParams track{};            // [SI]
    std::vector<double> speeds;        // [m/s]
    GridSpec grid;                     // as specified
    std::vector<double> f_hz;          // the grid [Hz]
    AnalysisOptions analysis;          // formulation, corrections, gravity, guards
    OutputSelection outputs;
    std::string deck_axle_layout;      // decks only: "per_axle" | "per_coefficient"
    std::vector<std::string> warnings; // e.g. "values look like SI but unit_system is US"
    nlohmann::json raw;                // the JSON form (for convert, sweep and echo)
};

/// Reads a JSON config (.json) or an FR9DOF deck (anything else, or forced by kind).
/// @throws CliError (66 no input, 65 data) or CliErrors (65, every problem found)
RunConfig load_run_config(const std::filesystem::path& file);

/// The JSON form of a RunConfig (in its unit system), as `convert` writes it.
nlohmann::json to_json_config(const RunConfig& config);
/// The FR9DOF deck form (19 cards, US units), as `convert` writes it.
std::string to_deck(const RunConfig& config);

/// Writes report.txt, CSVs, SVG plots and results.json of a run into outdir, each
/// through a temporary file renamed into place. @throws CliError (73/74)
void write_run_outputs(const RunConfig& config, const std::vector<SpeedResult>& results,
                       const std::filesystem::path& outdir);

/// results.json content (also used by `plot` to re-render).
nlohmann::json results_to_json(const RunConfig& config, const std::vector<SpeedResult>& results);

/// Writes `content` to `path` atomically (temporary in the same folder, then rename).
/// @throws CliError 73 when the file cannot be created, 74 on a write error
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// The config's model options, or with --formulation NAME ("fr9dof" | "corrected") that
/// formulation's defaults keeping the config's gravity (a property of the study).
ModelOptions model_options_with_override(const RunConfig& config, const std::string& formulation);

/// --speed values in the config's unit system -> [m/s]. @throws CliError 64 for a value <= 0,
/// for more speeds than a config may list, or (frequencies > 0: the run's grid) for more
/// speed x frequency evaluations than a config may ask for: the limits of config.md.
std::vector<double> command_line_speeds(const std::vector<double>& speeds, UnitSystem system,
                                        std::size_t frequencies = 0);

// Subcommand registration (each in its own cmd_*.cpp). Each adds a subcommand to app
// whose callback throws CliError/CliErrors on failure; main.cpp maps them to exit codes.
void register_run_command(CLI::App& app);
void register_validate_command(CLI::App& app);
void register_convert_command(CLI::App& app);
void register_plot_command(CLI::App& app);
void register_modes_command(CLI::App& app);
void register_critical_speed_command(CLI::App& app);
void register_sweep_command(CLI::App& app);

}  // namespace fr9dof::cli
