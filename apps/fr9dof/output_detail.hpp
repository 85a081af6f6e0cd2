// Internal declarations of the output side of the CLI (cmd_run.cpp, report.cpp, csv.cpp,
// svg_plot.cpp, results_json.cpp, atomic_file.cpp, cmd_plot.cpp). Not part of cli.hpp:
// nothing outside these files depends on them.
//
// Units: the library computes in SI. Every output is written in the config's unit system;
// the conversions below go through units.hpp only (si_factor / from_si / unit_label).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cli.hpp"

namespace fr9dof::cli::detail {

// ---------------------------------------------------------------------------------------
// Units of the outputs (results_json.cpp)

/// Unit of a response quantity q (0..14) itself, e.g. "ft", "rad", "lb".
std::string quantity_unit(int q, UnitSystem system);
/// Unit of the PSD of quantity q, e.g. "ft^2/Hz".
std::string quantity_psd_unit(int q, UnitSystem system);
/// Unit of the track input itself: alignment "ft" | "m", crosslevel "rad".
std::string track_input_unit(TrackInput input, UnitSystem system);
/// Unit of the track input PSD.
std::string track_input_psd_unit(TrackInput input, UnitSystem system);
/// Unit of the transfer function of q to the input, e.g. "ft/ft", "rad/ft", "lb/rad".
std::string transfer_unit(int q, TrackInput input, UnitSystem system);

/// Multiplier SI -> system for a PSD of dimension dim: 1/si_factor(dim)^2.
double psd_from_si_multiplier(Dimension dim, UnitSystem system);
/// Multiplier SI -> system for the PSD column c (0..14 quantities, 15 track input).
double spectrum_from_si_multiplier(int column, TrackInput input, UnitSystem system);
/// Multiplier SI -> system for the RMS column c (0..14 quantities, 15 track input).
double rms_from_si_multiplier(int column, TrackInput input, UnitSystem system);
/// Multiplier SI -> system for the transfer function of q to the input.
double transfer_from_si_multiplier(int q, TrackInput input, UnitSystem system);

/// Which matrix of the model.
enum class MatrixKind { mass, damping, stiffness };
/// Multiplier SI -> system of entry (i, j) of M, C or K: rows are the equations of the
/// DOFs (a force for lateral DOFs, a moment for angles), columns the coordinates (a
/// length or an angle). The same factor serves M, C and K (s is s in both systems).
double matrix_from_si_multiplier(int row, int col, UnitSystem system);
/// Unit label of entry (i, j) of M, C or K, e.g. "lb/ft", "lb ft/rad", "slug".
std::string matrix_unit(MatrixKind kind, int row, int col, UnitSystem system);
/// The matrix in the config's unit system.
Matrix9 matrix_in_units(const Matrix9& m_si, UnitSystem system);

/// Speed [m/s] -> config units, rounded to 12 significant digits (no conversion noise).
double speed_in_units(double speed_m_per_s, UnitSystem system);
/// The speed as used in file names: "40", "40.5".
std::string speed_tag(double speed_in_config_units);
/// "alignment" | "crosslevel".
std::string_view input_name(TrackInput input);

/// The warnings of a result, plus "unstable_speed" if the flag says so and the library
/// did not report it already.
std::vector<Warning> effective_warnings(const SpeedResult& r);

/// Name of the per-speed, per-input CSV, e.g. "alignment_v40.csv"; tags are made unique
/// over the run (a second speed printing as "40" gets "40_2").
std::vector<std::string> speed_tags(const RunConfig& config,
                                    const std::vector<SpeedResult>& results);

// ---------------------------------------------------------------------------------------
// Number formatting (report.cpp)

/// Fortran E format with `digits` significant digits and a leading zero:
/// fortran_e(1102, 4) == "0.1102E+04", fortran_e(-48000, 3) == "-0.480E+05",
/// fortran_e(0, 4) == "0.0" (as the FR9DOF listing prints zeros). Non-finite: "NaN", "Inf".
std::string fortran_e(double value, int digits);

// ---------------------------------------------------------------------------------------
// Renderers: pure functions from results to file contents.

/// report.txt, laid out like the FR9DOF listing.
std::string render_report(const RunConfig& config, const std::vector<SpeedResult>& results);

/// The per-speed, per-input CSV (RFC 4180, CRLF line ends).
std::string render_input_csv(const RunConfig& config, const SpeedResult& result, TrackInput input);
/// rms.csv: one row per speed and input.
std::string render_rms_csv(const RunConfig& config, const std::vector<SpeedResult>& results);
/// One RFC 4180 field: quoted when it holds a comma, a quote, CR or LF.
std::string csv_field(std::string_view text);

/// Escapes & < > " for SVG text and attributes (svg_plot.cpp).
std::string xml_escape(std::string_view text);

/// One output file: name inside the output folder and content.
struct OutputFile {
    std::string name;
    std::string content;
};

/// Every SVG plot of a results.json (as results_to_json writes it).
/// @throws CliError (65) with a JSON pointer when a key the plots need is missing
std::vector<OutputFile> render_plots(const nlohmann::json& results, const std::string& source);

// ---------------------------------------------------------------------------------------
// Writing (atomic_file.cpp)

/// Creates the folder (and parents). @throws CliError 73 when impossible or not a folder
/// @return true when it did not exist before
bool ensure_output_dir(const std::filesystem::path& outdir);

/// Writes every file into outdir atomically as a set: all contents go to temporary files
/// in outdir first; if any of them fails, every temporary is removed and nothing is
/// renamed. Then each is renamed into place. @throws CliError 73/74
void write_files_atomically(const std::filesystem::path& outdir,
                            const std::vector<OutputFile>& files);

/// True when `name` is a file name the output side writes (report.txt, results.json,
/// rms.csv, <input>_v<tag>.csv, *.svg): such files in OUTDIR are overwritten without --force.
bool is_output_file_name(const std::string& name);

/// Refuses an output set that would overwrite `input` (the config or deck read).
/// @throws CliError 73
void refuse_overwriting_input(const std::filesystem::path& outdir,
                              const std::vector<std::string>& names,
                              const std::filesystem::path& input);

/// Checks OUTDIR before a run: not a file, not the input, and (unless force) holding no
/// file other than earlier fr9dof outputs. @throws CliError 73
void precheck_output_dir(const std::filesystem::path& outdir, const std::filesystem::path& input,
                         bool force);

}  // namespace fr9dof::cli::detail
