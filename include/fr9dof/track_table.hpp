/// @file track_table.hpp
/// @brief Tabulated track spectra (docs/model.md section 14) and TrackSpectra: what the
/// analysis takes, either the constants of eqs. (15)-(16) or tables that replace them.
///
/// A table holds a one-sided spatial PSD S(Omega) at strictly increasing spatial
/// frequencies Omega [rad/m] (alignment [m^2/(rad/m)], crosslevel [rad^2/(rad/m)], the
/// convention of track_psd.hpp). Between two points it is interpolated linearly in
/// log S against log Omega (a power law per segment). Outside [Omega_1, Omega_n] a tail
/// rule applies: `error` (the value is undefined; the analysis refuses a band that needs
/// it) or `power_law` S(Omega) = S_end (Omega / Omega_end)^p with the user's exponent p.
/// Temporal at speed V: S(f) = (c pi / V) S(2 pi f / V), c = 2 for alignment; for
/// crosslevel c is the analysis' factor (2, or FR9DOF's 1.28: docs/model.md D8).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fr9dof/export.hpp"
#include "fr9dof/error.hpp"
#include "fr9dof/track_psd.hpp"

namespace fr9dof {

/// @brief What a table gives outside its spatial-frequency range.
struct TableTail {
    enum class Kind {
        error,      ///< nothing: a value there is an error
        power_law,  ///< S_end (Omega / Omega_end)^exponent
    };
    Kind kind = Kind::error;
    double exponent = 0;  ///< p [-] of the power law (power_law only), finite
};

/// @brief One tabulated one-sided spatial PSD, SI.
struct FR9DOF_API PsdTable {
    std::vector<double> omega;  ///< spatial frequencies Omega [rad/m]: > 0, strictly increasing, >= 2
    std::vector<double> psd;    ///< S [m^2/(rad/m)] or [rad^2/(rad/m)]: finite and > 0, same size
    TableTail below;            ///< rule for Omega < omega.front()
    TableTail above;            ///< rule for Omega > omega.back()

    /// @brief Broken rules; `field` names the table (e.g. "track/alignment_table").
    std::vector<ParameterProblem> problems(const std::string& field) const;
    /// @brief Whether S(Omega) is defined (inside the table or under a power-law tail).
    bool defined_at(double omega) const noexcept;
    /// @brief S(Omega) [SI], log-log interpolated; NaN where !defined_at(Omega).
    double operator()(double omega) const noexcept;
};

/// @brief The track spectra of an analysis: the constants of eqs. (15)-(16), and for either
/// input optionally a table that replaces its equation.
struct FR9DOF_API TrackSpectra {
    TrackPsdParams constants{};            ///< eqs. (15)-(16) [SI]
    std::optional<PsdTable> alignment;     ///< replaces eq. (15) when set
    std::optional<PsdTable> crosslevel;    ///< replaces eq. (16) when set

    TrackSpectra() = default;
    /// @brief The analytic spectra of eqs. (15)-(16). Explicit, so that the constants of a
    /// study with tables (io::Study::track.constants) cannot stand in for its spectra.
    explicit TrackSpectra(const TrackPsdParams& p) : constants(p) {}

    /// @brief Whether any input uses a table.
    bool tabulated() const noexcept { return alignment.has_value() || crosslevel.has_value(); }
    /// @brief Broken rules of the constants and of the tables.
    std::vector<ParameterProblem> problems() const;
};

/// @brief Alignment S_a(Omega) [m^2/(rad/m)]: the table or eq. (15); NaN outside a table
/// with an `error` tail.
FR9DOF_API double alignment_spatial_psd(const TrackSpectra& t, double omega_spatial);
/// @brief Crosslevel S_s(Omega) [rad^2/(rad/m)]: the table or eq. (16); NaN as above.
FR9DOF_API double crosslevel_spatial_psd(const TrackSpectra& t, double omega_spatial);
/// @brief Temporal alignment PSD [m^2/Hz] at f [Hz] and speed [m/s] (eq. 15 path unchanged).
FR9DOF_API double alignment_temporal_psd(const TrackSpectra& t, double speed, double f_hz);
/// @brief Temporal crosslevel PSD [rad^2/Hz]; conversion_factor_over_pi as track_psd.hpp.
FR9DOF_API double crosslevel_temporal_psd(const TrackSpectra& t, double speed, double f_hz,
                               double conversion_factor_over_pi = 2.0);

/// @brief The tables of `t` that replace every equation the track constant `path` (a path of
/// track_fields()) enters: AX (`track/alignment_constant`) enters eq. (15) only, APHI
/// (`track/crosslevel_constant`) and OMGS (`track/crosslevel_rolloff_frequency`) eq. (16)
/// only, OMGC (`track/rolloff_frequency`) both. Changing such a constant changes nothing in
/// an analysis on `t`.
/// @return "track/alignment_table", "track/crosslevel_table" or both joined by " and ";
///         "" when the constant still enters an equation of `t` (an input without a table)
///         or `path` is not a track constant
FR9DOF_API std::string tables_replacing(const TrackSpectra& t, std::string_view path);

/// @brief One band edge at which an analysis needs a table's spectrum and the table has none:
/// the spatial frequency Omega = 2 pi f / V of the grid's lowest or highest frequency f at
/// speed V lies outside the table, where its tail rule is `error`.
struct TableGap {
    bool crosslevel = false;      ///< the crosslevel table (else the alignment table)
    std::size_t speed_index = 0;  ///< position of the speed in the speeds checked
    double speed = 0;             ///< V [m/s]
    bool lowest = true;           ///< f is the grid's lowest frequency (else its highest)
    double f_hz = 0;              ///< f [Hz]
    double omega = 0;             ///< 2 pi f / V [rad/m]

    /// @brief "track/alignment_table" or "track/crosslevel_table".
    const char* table() const noexcept {
        return crosslevel ? "track/crosslevel_table" : "track/alignment_table";
    }
};

/// @brief The single coverage check of the tables: for each table of `t` (alignment, then
/// crosslevel), each speed in order and the grid's lowest then highest frequency, the band
/// edges where the table does not define the spectrum. Empty when `t` has no table or
/// `f_hz` is empty. Every speed is checked as given (a speed <= 0 or NaN needs a spectrum
/// at a spatial frequency no table defines unless a power-law tail covers it).
/// @param[in] speeds [m/s] @param[in] f_hz the grid [Hz], increasing
FR9DOF_API std::vector<TableGap> table_coverage_gaps(const TrackSpectra& t,
                                                     const std::vector<double>& speeds,
                                                     const std::vector<double>& f_hz);

/// @brief The gaps of table_coverage_gaps() as problems naming each speed ("speeds[i]", its
/// value [m/s], the spatial frequency it needs and the table's range), at most about
/// `max_problems` of them (the speeds of one table are cut once that many are listed).
FR9DOF_API std::vector<ParameterProblem> table_coverage_problems(
    const TrackSpectra& t, const std::vector<double>& speeds, const std::vector<double>& f_hz,
    std::size_t max_problems = 200);

/// @brief A table that samples a function at `points` log-spaced Omega in [omega_min,
/// omega_max] [rad/m] (e.g. eq. 15 to check the interpolation), with `error` tails.
FR9DOF_API PsdTable sample_table(double (*spatial_psd)(const TrackPsdParams&, double),
                      const TrackPsdParams& constants, double omega_min, double omega_max,
                      std::size_t points);

}  // namespace fr9dof
