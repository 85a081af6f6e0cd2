// Shared interface of the fr9dof CLI (apps/fr9dof): a thin layer over the library. Configs,
// decks, sweeps, every output file and the output folders are the I/O library's (fr9dof/io);
// the CLI parses the command line, handles signals, prints progress and messages, and maps
// errors to exit codes.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/fr9dof.hpp"
#include "fr9dof/io/io.hpp"
#include "fr9dof/io/output_folder.hpp"

namespace CLI {
class App;
class Option;
}

namespace fr9dof::cli {

// The I/O library's located errors and their sysexits codes are the CLI's.
using CliError = io::IoError;
using CliErrors = io::IoErrors;
using io::ExitCode;
using io::ok;
using io::usage;
using io::data_error;
using io::no_input;
using io::software;
using io::cant_create;
using io::io_error;

/// Blocks SIGINT and SIGTERM and starts the thread that takes them (signals.cpp): it removes
/// the temporaries of the outputs being written, says so and exits 130/143. Called by main()
/// before any other thread exists; idempotent.
void install_signal_thread();

/// The output folder of a command (io::OutputFolder): --sync applied, and the signal
/// thread started (signals.cpp), so that SIGINT/SIGTERM undo it and exit 130/143.
/// @throws CliError 73 (io::OutputFolder's checks)
io::OutputFolder output_folder(const std::filesystem::path& target,
                               std::vector<std::filesystem::path> inputs, bool force,
                               io::Keep keep = io::Keep::foreign);

/// A command that can stop early and keep what it has (optimize: the best design found) sets
/// `flag` while it computes: the first SIGINT then sets *flag and says so instead of exiting;
/// a second SIGINT, or SIGTERM, exits as before (130, 143). nullptr: every signal exits.
void set_interrupt_flag(std::atomic<bool>* flag);

/// Writes one output file atomically (io::write_output_file with --sync), never over one of
/// `inputs`; "-" writes to stdout. @throws CliError 73 when it cannot be created, 74 on a
/// write error
void write_output_file(const std::filesystem::path& path, std::string_view content,
                       std::vector<std::filesystem::path> inputs = {});
/// The checks of write_output_file before a long computation (io::check_output_file);
/// nothing for "-". @throws CliError 64/73
void check_output_file(const std::filesystem::path& path,
                       std::vector<std::filesystem::path> inputs = {});
/// Writes text to stdout. @throws CliError 74 "<stdout>: write error: REASON"
void write_stdout(std::string_view text);
/// An option naming an output file or folder: an empty name is refused (64).
CLI::Option* add_output_option(CLI::App& cmd, const std::string& names, std::string& target,
                       const std::string& help);


/// --speed values in the config's unit system -> [m/s]. @throws CliError 64 for a value <= 0,
/// for more speeds than a config may list, or (frequencies > 0: the run's grid) for more
/// speed x frequency evaluations than a config may ask for: the limits of config.md.
std::vector<double> command_line_speeds(const std::vector<double>& speeds, UnitSystem system,
                                        std::size_t frequencies = 0);

/// -q/--quiet: no warnings, notes or progress (errors still print). -v/--verbose: also the
/// timing and the kernel version. Set by main.cpp once the command line is parsed.
bool quiet();
bool verbose();
/// --sync: every output file and its folder are fsync'ed (docs/cli.md, "durability");
/// without it nothing is, and the atomic rename alone guards against a half-written set.
bool sync_outputs();

/// The progress line of a long command on stderr, shown only on a terminal and without -q:
/// each update overwrites the last ("\r" text "\x1b[K"), at most 5 a second unless forced;
/// clear() erases it before the command's own messages.
class ProgressLine {
public:
    /// @param[in] wanted false: never shown (e.g. a run of 3 speeds or fewer)
    explicit ProgressLine(bool wanted = true);
    bool shown() const { return shown_; }
    void update(const std::string& text, bool force = false);
    void clear();

private:
    bool shown_;
    std::chrono::steady_clock::time_point last_;
};

/// The CPUs this process may run on (its affinity mask: taskset, cgroups' cpusets), at
/// least 1: what --threads 0 means, and the threads `run` and `ride` compute speeds on.
unsigned usable_cpus();

/// "" when text is a plain decimal number (sign, digits, point, exponent), else a message:
/// the check of CLI11 validators on number options (no "0x10", no empty list item).
std::string check_number_text(const std::string& text);

/// "" when text is a seed: a whole number 0 .. 2^64-1 in decimal digits (no sign: "-1" would
/// wrap to 2^64-1), else a message.
std::string check_seed_text(const std::string& text);

/// The numbers of a repeatable, comma-separated option ("40,60" "80"): each item a plain
/// decimal number (check_number_text). @throws CliError 64 naming the option and the item
std::vector<double> parse_number_list(const std::string& option,
                                      const std::vector<std::string>& texts);

/// The options several commands share, each added the one way. CONFIG: the required
/// positional config or deck.
void add_config_argument(CLI::App& cmd, std::string& config);
/// --formulation fr9dof|corrected (io::model_options_with_override).
void add_formulation_option(
    CLI::App& cmd, std::string& formulation,
    const std::string& help =
        "override the config's formulation (resets the corrections to its defaults)");
/// --speed, repeatable and comma-separated, one value per --speed token; the callback
/// parses the texts (parse_number_list) so that "40,,60" and "0x10" exit 64.
void add_speeds_option(CLI::App& cmd, std::vector<std::string>& texts,
                       const std::string& help =
                           "speed in the config's unit system (ft/s for US, m/s for SI); "
                           "repeat it or give a comma-separated list; replaces the config's "
                           "speeds");

/// One help style for every subcommand: the metavars of docs/cli.md (`--speed V ...`,
/// `--formulation fr9dof|corrected`, no CLI11 type names), "(required)", descriptions
/// wrapped to 80 columns. Called once all subcommands are registered.
void tidy_help(CLI::App& app);

/// Prints each of the input's warnings as "fr9dof: warning: ..." on stderr.
void print_input_warnings(const io::Study& study);

// Subcommand registration (each in its own cmd_*.cpp). Each adds a subcommand to app
// whose callback throws CliError/CliErrors on failure; main.cpp maps them to exit codes.
void register_run_command(CLI::App& app);
void register_validate_command(CLI::App& app);
void register_convert_command(CLI::App& app);
void register_plot_command(CLI::App& app);
void register_modes_command(CLI::App& app);
void register_critical_speed_command(CLI::App& app);
void register_sweep_command(CLI::App& app);
void register_creep_command(CLI::App& app);
void register_ride_command(CLI::App& app);

}  // namespace fr9dof::cli
