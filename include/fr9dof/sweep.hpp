/// @file sweep.hpp
/// @brief Parameter studies: speeds x parameter variants on all cores, streamed in case order.
///
/// A sweep is the Cartesian product of a list of speeds and of zero or more parameter
/// axes. An axis changes one or several scalar fields of VehicleParams (any path of
/// parameter_fields()) or the track constants (any path of track_fields()), either by scale
/// factors or by a list of values. The axis creep_scale_axis() scales Kalker's four
/// creep coefficients F11, F12, F22 and F33 together, the sensitivity check the manual
/// recommends for every configuration (30 % to 100 % of Kalker's values).
///
/// Creep forms: with SweepDefinition::creep set, every case derives F11..F33 again
/// (derive_creep(), creep.hpp) from the case's car (its static wheel load, its rolling
/// radius) and the case's form inputs, which axes name by the paths of creep_form_fields()
/// ("creep/wheel_load", "creep/factor", ...; values in SI, the field's unit). In a case:
/// the axes on the car and track apply first, then a static wheel load is taken from the
/// case's car, then the axes on the form's inputs apply, then the coefficients are derived,
/// then scale axes on the coefficients (creep_scale) multiply the derived values. A value
/// axis on a coefficient (creep/f11 ...) contradicts the form and is a problem, as is an
/// axis on a form input without a form (or on a Kalker input of a "manual" form).
///
/// Case numbering (row major, the first axis slowest, the speed fastest):
///   index = ((i_0 n_1 + i_1) n_2 + ... + i_{m-1}) n_speeds + i_speed,
/// i_k the value index on axis k (n_k values), i_speed the index in `speeds`.
///
/// Each case is computed independently by analyse_speed() (analysis.hpp) on the case's
/// parameters, with the same code and the same operation order whatever the thread that
/// runs it: results are bit-identical for any thread count and any sharding, and a case's
/// RMS values, cutoff shares, stability flag and warnings are exactly analyse_speed()'s at
/// that speed with those parameters (its per-frequency tables are not kept).
///
/// Tabulated track spectra (track_table.hpp): the base track is a TrackSpectra, the constants
/// of eqs. (15)-(16) and optionally a table per input (a TrackPsdParams converts to it
/// implicitly). A case's spectra are the base tables, unchanged, with the case's constants.
/// An axis on a constant that the tables replace in every equation it enters
/// (tables_replacing(): AX with an alignment table; APHI or OMGS with a crosslevel table;
/// OMGC with both) would change nothing and is a problem naming the axis and the table(s);
/// the constants of an input without a table stay sweepable (OMGC with one table changes
/// the other input's equation only). Every sweep speed's band 2 pi f / V must lie inside a
/// table with an `error` tail (run_sweep checks it before any case runs).
///
/// Ride (opt-in, SweepOptions::ride): each case's ride indices at the body points, computed
/// on the worker thread by extended_responses() (extended_response.hpp) from the case's
/// SpeedResult with the given options, and kept compactly (SweepCaseResult::ride: per point
/// and input the acceleration rms, Sperling Wz and ISO 2631-1 a_w with their band flags; no
/// per-frequency PSDs). They are exactly extended_responses()'s values for that case, and as
/// deterministic as the rest (same bits for any thread count and sharding).
///
/// Memory: results are delivered one by one, in increasing case index, to a callback on
/// the calling thread; at most SweepOptions::max_pending results wait for delivery, so a
/// sweep's memory does not grow with its number of cases (only with the grid size and
/// the thread count).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/analysis.hpp"
#include "fr9dof/creep.hpp"
#include "fr9dof/extended_response.hpp"
#include "fr9dof/track_psd.hpp"
#include "fr9dof/track_table.hpp"
#include "fr9dof/vehicle.hpp"

namespace fr9dof {

/// @brief How an axis changes its fields.
enum class AxisKind {
    scale,  ///< field = base value * factor  (factors dimensionless)
    value   ///< field = value                (values in SI, the field's unit)
};

/// @brief One parameter axis of a sweep.
struct SweepAxis {
    /// Name used in outputs, e.g. "creep_scale" or "front_suspension/lateral_stiffness".
    std::string name;
    /// The fields it changes, all by the same factor or set to the same value: paths of
    /// parameter_fields() (vehicle), track_fields() (e.g. "track/alignment_constant") or,
    /// with SweepDefinition::creep, creep_form_fields() (e.g. "creep/wheel_load").
    std::vector<std::string> paths;
    AxisKind kind = AxisKind::scale;
    /// Scale factors [-] or values [SI unit of the fields]; at least one.
    std::vector<double> values;
};

/// @brief An axis that scales one field. @param[in] path a parameter_fields() or track_fields()
/// path
FR9DOF_API SweepAxis scale_axis(const std::string& path, std::vector<double> factors);
/// @brief An axis that sets one field to each value [SI] in turn.
FR9DOF_API SweepAxis value_axis(const std::string& path, std::vector<double> values_si);
/// @brief The axis "creep_scale": F11, F12, F22 and F33 scaled together by each factor [-]
/// (the manual recommends 0.3 to 1.0, i.e. 30 % to 100 % of Kalker's coefficients).
FR9DOF_API SweepAxis creep_scale_axis(std::vector<double> factors);

/// @brief What to sweep: speeds x the product of the axes.
struct SweepDefinition {
    std::vector<double> speeds;   ///< [m/s], each > 0; at least one
    std::vector<SweepAxis> axes;  ///< may be empty (a plain speed sweep)
    /// The creep form the base car's F11..F33 came from, if any: each case derives them
    /// again from its own car and form inputs (see the file comment).
    std::optional<CreepForm> creep;
};

/// @brief Number of cases: speeds.size() times the product of the axes' sizes.
/// @throws InvalidParameter when the product overflows std::size_t
FR9DOF_API std::size_t case_count(const SweepDefinition& sweep);

/// @brief The inputs of one case.
struct SweepCase {
    std::size_t index = 0;                 ///< case index (see the file comment)
    double speed = 0;                      ///< [m/s]
    std::vector<std::size_t> value_index;  ///< per axis: the index into axis.values
    std::vector<double> axis_values;       ///< per axis: the factor [-] or value [SI] applied
    VehicleParams vehicle{};               ///< base vehicle with the case's changes [SI]
    /// Base spectra with the case's changes [SI]: track.constants are the base constants
    /// with the case's axes applied, track.alignment / track.crosslevel the base tables
    /// (what analyse_speed takes). Was a TrackPsdParams: read a constant as
    /// track.constants.alignment_constant.
    TrackSpectra track{};
};

/// @brief Builds case `index` from the base parameters (with SweepDefinition::creep, its
/// F11..F33 derived again). Does not validate the result.
/// @param[in] base_vehicle vehicle [SI] the axes change
/// @param[in] base_track spectra [SI]: the constants the axes change and the tables (if any),
///            copied into the case unchanged (a TrackPsdParams converts: no tables)
/// @param[in] sweep speeds [m/s] and axes @param[in] index case index < case_count(sweep)
/// @throws InvalidParameter when index >= case_count(sweep), an axis path is unknown or the
///         case's creep form inputs are bad
FR9DOF_API SweepCase sweep_case(const VehicleParams& base_vehicle, const TrackSpectra& base_track,
                     const SweepDefinition& sweep, std::size_t index);

/// @brief Every problem of a sweep: no speeds, a speed <= 0 or not finite, an empty axis,
/// an unknown path, a non-finite factor or value, an axis on a creep form input without a
/// form (or a Kalker input of a "manual" form), a value axis on a coefficient the form
/// derives, a variant whose creep form inputs are bad, and every rule that a parameter variant
/// breaks (VehicleParams::problems(), TrackPsdParams::problems()), the field named
/// "<axis name>=<value>: <field>" so that the variant can be found. Each distinct variant
/// is checked once (speeds do not change parameters). With tables: an axis on a constant
/// the tables replace (file comment; field "<axis name>: <path>", the rule naming the
/// table), and the tables' own rules (PsdTable::problems(), once, not per variant). The
/// tables' coverage of the band needs the grid: run_sweep checks it.
/// @param[in] base_vehicle vehicle [SI] @param[in] base_track spectra [SI] (constants and
///            optional tables; a TrackPsdParams converts) @param[in] sweep speeds [m/s], axes
FR9DOF_API std::vector<ParameterProblem> sweep_problems(const VehicleParams& base_vehicle,
                                             const TrackSpectra& base_track,
                                             const SweepDefinition& sweep);

/// @brief Which cases to run and how (Ceres Solver::Options style: defaults that work,
/// problems() listing every broken rule).
struct FR9DOF_API SweepOptions {
    /// How each case is analysed (analyse_speed's options: model, stability guard, warnings).
    AnalysisOptions analysis;
    /// Threads computing cases, the calling thread included (threads - 1 are started; the
    /// calling thread delivers the results in order and computes cases while it waits);
    /// 0 = std::thread::hardware_concurrency() (at least 1). With 1, every case runs on the
    /// calling thread. The thread count never changes the results.
    unsigned threads = 0;
    /// Shard: run only the cases with index % shard_count == shard_index (0-based; the
    /// CLI's --shard K/N is shard_index = K-1, shard_count = N). The union of the N
    /// shards is the whole sweep, each case in exactly one shard.
    std::size_t shard_index = 0;
    std::size_t shard_count = 1;
    /// Results held at most while waiting for their turn to be delivered (bounds memory);
    /// 0 = 4 * threads.
    std::size_t max_pending = 0;
    /// Ride indices per case (the file comment): the body points and the coherence of the
    /// combined input (peak_duration_s and peak_distance play no part in the kept values).
    /// Empty body_points: default_body_points() of each case's car (an axis on a truck
    /// distance or the c.g. height moves them with it). Unset (default): no ride values,
    /// the sweep exactly as without this option. Checked by run_sweep before any case runs
    /// (ExtendedOptions::problems()).
    std::optional<ExtendedOptions> ride;

    /// @brief Every broken rule: shard_count 0, shard_index >= shard_count, the analysis
    /// options' (AnalysisOptions::problems(), field prefixed "analysis.") and the ride
    /// options' (ExtendedOptions::problems(), field prefixed "ride.").
    std::vector<ParameterProblem> problems() const;
};

/// @brief The result of one case: RMS values and the stability flag.
struct SweepCaseResult {
    std::size_t index = 0;                 ///< case index
    double speed = 0;                      ///< [m/s]
    std::vector<std::size_t> value_index;  ///< per axis, as SweepCase
    std::vector<double> axis_values;       ///< per axis: factor [-] or value [SI]
    /// RMS over the band [SI unit of each quantity], columns as InputResponse::rms:
    /// the 15 quantities of response.hpp, then the track input (kTrackInputColumn).
    std::array<double, kSpectra> alignment_rms{};
    std::array<double, kSpectra> crosslevel_rms{};
    /// Share of each column's variance outside the band (integrator.hpp).
    std::array<double, kSpectra> alignment_cutoff_share{};
    std::array<double, kSpectra> crosslevel_cutoff_share{};
    StabilityFlag stability;        ///< eigenvalue check (checked = false if not run)
    std::vector<Warning> warnings;  ///< as SpeedResult::warnings
    /// With SweepOptions::ride: per body point (in the options' order, or the defaults'),
    /// extended_responses()'s BodyPointRide of the case: acceleration_rms [m/s^2],
    /// sperling_wz [-] and iso2631_wd_rms [m/s^2] per ExtendedInput (alignment,
    /// crosslevel, combined), each index with its band_complete / valid flags. The
    /// extended responses' own warnings (an incomplete ride band) are not added to
    /// `warnings`: the flags carry them. Empty without SweepOptions::ride, and for a
    /// failed case.
    std::vector<BodyPointRide> ride;
    /// Empty when computed; otherwise why the case failed (fr9dof::Error's message), the
    /// RMS values are NaN and `ride` is empty. A failed case does not stop the sweep.
    std::string error;
};

/// @brief Called once per case of the shard, in increasing case index, on the calling thread.
using SweepCallback = std::function<void(const SweepCaseResult&)>;

/// @brief Counts of a finished sweep.
struct SweepSummary {
    std::size_t cases_total = 0;  ///< case_count() of the whole sweep
    std::size_t cases_run = 0;    ///< cases of this shard (delivered to the callback)
    std::size_t unstable = 0;     ///< cases whose stability check found Re(s) >= 0
    std::size_t failed = 0;       ///< cases with a non-empty error
    unsigned threads = 1;         ///< worker threads used
};

/// @brief Runs the cases of the shard on `options.threads` threads and hands each result
/// to `on_result` in increasing case index.
/// @param[in] base_vehicle vehicle [SI] the axes change
/// @param[in] base_track spectra [SI]: eqs. (15)-(16) constants the axes change, and an
///            optional table per input that every case uses as it is (a TrackPsdParams
///            converts: no tables, eqs. 15-16 as before)
/// @param[in] f_hz grid [Hz] (validate_grid)
/// @param[in] sweep speeds [m/s] and axes
/// @param[in] options each case's analysis options, threads, shard, memory bound, ride
/// @param[in] on_result receives every result; an exception it throws stops the sweep
///            (the workers are joined) and is rethrown
/// @throws InvalidParameter listing all of sweep_problems() and options.problems() before
///         any case runs, on a bad grid, or when a sweep speed's band 2 pi f_1 / V ..
///         2 pi f_n / V [rad/m] leaves a table whose tail rule there is `error` (field
///         "speeds[i]", the value the speed [m/s], the rule naming the table); rethrows a
///         worker's non-fr9dof exception (e.g. bad_alloc)
FR9DOF_API SweepSummary run_sweep(const VehicleParams& base_vehicle, const TrackSpectra& base_track,
                       const std::vector<double>& f_hz, const SweepDefinition& sweep,
                       const SweepOptions& options, const SweepCallback& on_result);

}  // namespace fr9dof
