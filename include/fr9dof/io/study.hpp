/// @file io/study.hpp
/// @brief A study as read from a JSON config or an FR9DOF deck: the car, the track, the
/// speeds, the grid, the formulation, the outputs and an optional parameter sweep.
///
/// Every physical value of a Study is SI (kg, m, N, s, rad, Hz); `unit_system` is the unit
/// system the file was written in, and the one its outputs use. Types here are plain
/// structs and standard containers: their layout does not depend on compiler flags.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/analysis.hpp"
#include "fr9dof/export.hpp"
#include "fr9dof/extended_response.hpp"
#include "fr9dof/frequency_grid.hpp"
#include "fr9dof/io/error.hpp"
#include "fr9dof/optimize.hpp"
#include "fr9dof/creep.hpp"
#include "fr9dof/export.hpp"
#include "fr9dof/sweep.hpp"
#include "fr9dof/track_psd.hpp"
#include "fr9dof/track_table.hpp"
#include "fr9dof/units.hpp"
#include "fr9dof/vehicle.hpp"

namespace fr9dof::io {

/// @name Limits that every input obeys (docs/reliability.md)
/// @{
inline constexpr std::size_t kMaxInputBytes = 16u << 20;         ///< 16 MiB per config or deck
/// results.json read by `fr9dof plot`: 192 MiB, since reading one takes about 21 times its
/// size (the located JSON tree), within 4 GiB (read_results_file).
inline constexpr std::size_t kMaxResultsBytes = std::size_t{192} << 20;
inline constexpr std::size_t kMaxSpeeds = 10'000;                ///< speeds of one study
inline constexpr std::size_t kMaxGridPoints = 100'000;           ///< frequencies of one grid
inline constexpr std::size_t kMaxEvaluations = 2'000'000;        ///< speeds x frequencies
inline constexpr double kMinSpeed = 0.01;     ///< [m/s] plausible speeds: 0.01 m/s (0.0328 ft/s) ..
inline constexpr double kMaxSpeed = 1000.0;   ///< [m/s] .. 1000 m/s (3281 ft/s), every command
/// Memory and output of one run per speed x frequency point (measured: 20 speeds x 100,000
/// frequencies took 16.9 GB), and the limit a run's estimate must stay within.
inline constexpr double kRunBytesPerPoint = 8.5e3;
inline constexpr double kMaxRunBytes = 4.0 * 1024 * 1024 * 1024;  ///< 4 GiB
/// Memory of one ride body point at one speed and frequency [bytes]: its responses to the
/// three inputs and its share of ride.csv, ride.json and the extended tables (measured: 434 MB
/// more for 1,500 more points x 4 speeds x 146 frequencies).
inline constexpr double kRideBytesPerBodyPoint = 500;
inline constexpr std::size_t kMaxSweepCases = 10'000'000;  ///< speeds x variants of one sweep
inline constexpr std::size_t kMaxLabelLength = 80;               ///< FR9DOF's 20A4 label card
/// @}

/// @brief How the frequency grid was specified (echoed in reports and results.json).
struct GridSpec {
    std::string kind = "fr9dof";  ///< "fr9dof" | "log" | "linear" | "list"
    double fstart_hz = 0.1;       ///< first frequency [Hz]
    double fstop_hz = 20.0;       ///< last frequency [Hz]
    int points_per_decade = 40;   ///< fr9dof kind [1/decade]
    std::size_t points = 0;       ///< log / linear kinds: number of points [-]
};

/// @brief Runs of more speeds than this get no per-frequency transfer tables unless asked
/// (OutputSelection::transfer unset): the lean default of a speed study (docs/cli.md).
inline constexpr std::size_t kTransferTablesMaxSpeeds = 3;

/// @brief Which outputs a run writes.
struct OutputSelection {
    bool report = true;        ///< report.txt
    bool csv = true;           ///< per speed and input CSV tables (<input>_v<speed>.csv)
    bool rms = true;           ///< rms.csv (one row per speed and input)
    bool plots = true;         ///< SVG plots
    bool results_json = true;  ///< results.json
    /// Per-frequency transfer functions (magnitude, phase) in results.json, the per-speed
    /// CSV tables and the transfer plots. Unset: only when the run has at most
    /// kTransferTablesMaxSpeeds speeds.
    std::optional<bool> transfer;
    /// Per-frequency PSD tables: the report's PSD tables and the per-speed CSV tables
    /// (with `csv`). Unset: as `transfer` when that is set, else only when the run has at
    /// most kTransferTablesMaxSpeeds speeds (the report then prints the matrices and RMS
    /// values per speed, the PSDs are in results.json).
    std::optional<bool> tables;
    /// The extended responses (docs/model.md section 13) in results.json, extended_rms.csv
    /// and the extended_psd_v<tag>.csv tables, and with a "ride" object the ride files
    /// (ride.json, ride.csv, the ride plots and report section). Unset: on exactly when the
    /// config has a "ride" object. The config's "outputs": {"extended": true|false};
    /// `--outputs` sets it (true when the list names `extended` or `all`, else false: a
    /// list replaces the selection, so `--outputs rms` writes no ride files).
    std::optional<bool> extended;

    /// @brief Whether a run of `speeds` speeds writes the transfer tables.
    bool transfer_for(std::size_t speeds) const {
        return transfer.value_or(speeds <= kTransferTablesMaxSpeeds);
    }
    /// @brief Whether a run of `speeds` speeds writes the per-frequency PSD tables.
    bool tables_for(std::size_t speeds) const {
        return tables.value_or(transfer.value_or(speeds <= kTransferTablesMaxSpeeds));
    }
};

/// @brief The "sweep" object of a config, typed, in SI and validated on load.
struct SweepSpec {
    /// Speeds [m/s] and axes (scale factors [-] or values [SI unit of the field]).
    SweepDefinition definition;
    /// True when the sweep gave its own "speeds"; false when it uses the study's speeds.
    bool speeds_given = false;
};

/// @brief The "optimize" object of a config (docs/config.md), typed, in SI and checked on load
/// (fr9dof::OptimizeProblem::problems()).
struct OptimizeSpec {
    std::vector<DesignVariable> variables;  ///< bounds and start [SI unit of the paths]
    /// The objective; each term's weight is the config's weight times the term's factor SI ->
    /// config units, so that the objective's value is in the config's units (weight 1: the
    /// term itself, e.g. ft for an RMS displacement of a US config).
    Objective objective;
    std::vector<double> weights;            ///< the weights as written [-]
    bool speeds_given = false;              ///< the objective gave "speeds" (else the study's)
    std::vector<DesignConstraint> constraints;  ///< bounds and speeds [SI]
    OptimizeAlgorithm algorithm = OptimizeAlgorithm::cobyla;  ///< "solver": {"algorithm"}
    bool algorithm_given = false;           ///< "solver" named the algorithm
    int max_evaluations = 200;              ///< "solver": {"max_evaluations"}
    double x_tolerance = 1e-5;              ///< "solver": {"x_tolerance"} on the scaled [0, 1] variables
};

/// @brief A study as read from a JSON config or an FR9DOF deck. Physics values are SI.
struct Study {
    std::filesystem::path source;      ///< the file it was read from (may be empty)
    std::string source_kind;           ///< "json" | "deck"
    std::string label;                 ///< FR9DOF card 4 / "label"
    UnitSystem unit_system = UnitSystem::US;  ///< of the input; outputs use it too
    VehicleParams vehicle{};           ///< [SI]
    /// The track spectra as the analysis takes them [SI]: the constants of eqs. (15)-(16)
    /// ("/track"), and the tables that replace an equation when the config gives
    /// "/track/alignment_table" or "/track/crosslevel_table" (docs/config.md). Pass it
    /// whole to analyse_speed: `track.constants` alone drops the tables.
    TrackSpectra track{};
    /// Where each table came from, as outputs name it (sweep.json, summary.csv): the
    /// table's "file" as the config writes it (relative to the config's folder), or empty
    /// for an inline table (or one a program set).
    std::string alignment_table_file;
    std::string crosslevel_table_file;  ///< as alignment_table_file
    std::vector<double> speeds;        ///< [m/s]
    GridSpec grid;                     ///< as specified
    std::vector<double> f_hz;          ///< the grid [Hz]
    AnalysisOptions analysis;          ///< formulation, corrections, gravity, guards
    OutputSelection outputs;           ///< what a run writes
    std::optional<SweepSpec> sweep;    ///< the config's "sweep" object, if any
    std::optional<OptimizeSpec> optimize;  ///< the config's "optimize" object, if any
    /// The config's "ride" object, if any [SI]: body points, coherence, peak duration.
    /// When set, `run` also writes the extended responses (io/ride.hpp).
    std::optional<ExtendedOptions> ride;
    std::string deck_axle_layout;      ///< decks only: "per_axle" | "per_coefficient"
    /// The config's "creep" form ("from": "manual" | "kalker"), when F11..F33 were derived
    /// from it rather than given as four numbers: vehicle.creep holds what it gave, and a
    /// sweep derives each case's coefficients with it (SweepDefinition::creep). Its
    /// gravity is the study's (analysis.model.gravity) and its contact's rolling radius
    /// the car's (vehicle.wheel_radius) when read.
    std::optional<CreepForm> creep_form;
    /// Located warnings of the input, e.g. "FILE: /car_body/mass: ... looks like SI but
    /// unit_system is US".
    std::vector<std::string> warnings;
};

/// @brief One scalar parameter of a study as files name it: the vehicle fields
/// (parameter_fields()) and the track fields (track_fields()) under their JSON pointers.
struct FR9DOF_IO_API ParameterLeaf {
    std::string pointer;                ///< JSON pointer, e.g. "/wheel_rail/axles/0/conicity"
    std::vector<std::string> segments;  ///< pointer segments (array positions 0-based)
    std::string_view symbol;            ///< FR9DOF symbol, e.g. "ALAM11"
    std::string_view description;       ///< FR9DOF description
    Dimension dimension = Dimension::dimensionless;  ///< unit of the value
    const ParameterField* vehicle = nullptr;  ///< exactly one of vehicle / track is set
    const TrackField* track = nullptr;

    /// @brief The value in `s` [SI].
    double get(const Study& s) const;
    /// @brief Sets the value in `s` [SI]. Does not validate.
    void set(Study& s, double value_si) const;
    /// @brief Address of the field inside `s`.
    const double* address(const Study& s) const;
};

/// @brief Vehicle leaves (parameter_fields() order) then track leaves (track_fields() order).
FR9DOF_IO_API const std::vector<ParameterLeaf>& parameter_leaves();

/// @brief The leaf of a JSON pointer ("/car_body/mass") or of a library path
/// ("car_body/mass"), or nullptr.
FR9DOF_IO_API const ParameterLeaf* find_parameter(std::string_view pointer_or_path);

/// @brief Every rule the study's car and track constants break (VehicleParams::problems(),
/// then TrackPsdParams::problems()), located as a config's: at "FILE: /json/pointer" of the
/// parameter, "value V RULE" with V in the study's unit system (the shortest decimal that
/// converts back to the SI value); a problem of no parameter at "FILE" as "FIELD: value V
/// [SI] RULE". The one path of configs, decks and the Python module (empty when none).
/// @param[in] file the name the errors start with (a file, or "<study>")
FR9DOF_IO_API std::vector<IoError> parameter_errors(const Study& study, const std::string& file);

/// @brief The model options of a study, or with `formulation` ("fr9dof" | "corrected") that
/// formulation's defaults keeping the study's gravity (a property of the study, not of the
/// formulation). An empty name keeps the study's options.
FR9DOF_IO_API ModelOptions model_options_with_override(const Study& study,
                                                       const std::string& formulation);

/// @brief The limits on speeds x frequencies (kMaxEvaluations, and the memory estimate
/// kRunBytesPerPoint, plus kRideBytesPerBodyPoint for each body point of a "ride" object,
/// against kMaxRunBytes) as a message, or "" when `speeds` speeds on a grid of `frequencies`
/// points with `body_points` ride body points are within them.
FR9DOF_IO_API std::string check_evaluation_count(std::size_t speeds, std::size_t frequencies,
                                                 std::size_t body_points = 0);

/// @brief The plausible speed range (kMinSpeed .. kMaxSpeed) as a message naming the value
/// and the range in the study's units, or "" when `speed_m_per_s` lies within it.
FR9DOF_IO_API std::string check_speed_range(double speed_m_per_s, UnitSystem system);

/// @brief Speeds given in `system`'s unit (a command line's --speed) -> [m/s], checked as a
/// config's: each > 0 and within check_speed_range, at most kMaxSpeeds of them and, with
/// `frequencies` > 0 (the run's grid), within check_evaluation_count.
/// @throws IoError (64) located at `where` (e.g. "--speed") for the first broken rule
FR9DOF_IO_API std::vector<double> speeds_to_si(const std::vector<double>& speeds,
                                               UnitSystem system, std::size_t frequencies,
                                               const std::string& where);

/// @brief The speed [m/s] in the study's unit system, rounded to 12 significant digits (no
/// conversion noise): 12.192 m/s -> 40 ft/s.
FR9DOF_IO_API double speed_in_units(double speed_m_per_s, UnitSystem system);

}  // namespace fr9dof::io
