/// @file integrator.hpp
/// @brief RMS values by the trapezoid rule over the grid, and the band cut-off share.
///
///   S_q(f) = |T_q(f)|^2 S_input(f),    RMS_q = sqrt( sum_k (f_{k+1}-f_k) (S_k + S_{k+1}) / 2 )
/// as FR9DOF computes it (listing 00247000-00270000; docs/model.md eq. 28 and sec. 6.2).
/// The band [f_1, f_n] is reported, with the share of the variance it leaves out.
///
/// One implementation of each: TrapezoidAccumulator is the trapezoid rule (fed point by
/// point, as analyse_speed's frequency loop does, or over whole vectors by
/// trapezoid_integral and trapezoid_rms), cutoff_share is the band cut-off share.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "fr9dof/export.hpp"

namespace fr9dof {

/// @brief Trapezoid sums of N PSD columns, accumulated one frequency point at a time.
///
///   sum_q += (f_k - f_{k-1}) / 2 * (S_{k-1,q} + S_{k,q})   for each point k after the first
///
/// in the order the points are added (increasing f): fed the points of a vector, a column's
/// sum is trapezoid_integral of that vector bit for bit. add() is inline and allocates
/// nothing, for frequency loops; start_range() continues the sums on a disjoint range.
template <std::size_t N>
class TrapezoidAccumulator {
public:
    using Row = std::array<double, N>;

    /// @brief Adds the point (f_hz, s): the trapezoid from the range's previous point, if any.
    void add(double f_hz, const Row& s) noexcept {
        if (range_points_++ > 0) {
            const double half_df = 0.5 * (f_hz - f_prev_);
            for (std::size_t q = 0; q < N; ++q) sums_[q] += half_df * (s_prev_[q] + s[q]);
        }
        ++points_;
        f_prev_ = f_hz;
        s_prev_ = s;
    }
    /// @brief The next point starts a new range: no trapezoid joins it to the last point,
    /// the sums go on (the variance of two disjoint ranges).
    void start_range() noexcept { range_points_ = 0; }

    /// @brief Trapezoid integrals of the columns so far [unit^2].
    const Row& sums() const noexcept { return sums_; }
    /// @brief sqrt of column q's trapezoid integral: its RMS [unit].
    double rms(std::size_t q) const noexcept { return std::sqrt(sums_[q]); }
    /// @brief Points added, all ranges together.
    std::size_t points() const noexcept { return points_; }

private:
    Row sums_{};
    Row s_prev_{};
    double f_prev_ = 0;
    std::size_t range_points_ = 0;
    std::size_t points_ = 0;
};

/// @brief sqrt of the trapezoid integral of psd over f. Sizes must match, >= 2 points.
/// @param[in] f_hz grid [Hz], increasing @param[in] psd values [unit^2/Hz]
/// @return RMS [unit]
FR9DOF_API double trapezoid_rms(const std::vector<double>& f_hz, const std::vector<double>& psd);

/// @brief Trapezoid integral of psd over f [unit^2] (TrapezoidAccumulator<1>).
FR9DOF_API double trapezoid_integral(const std::vector<double>& f_hz, const std::vector<double>& psd);

/// @brief The band cut-off share of a column: the share of its variance that lies outside
/// the band [f_1, f_n],
///
///   share = V_out / (V_band + V_out),    V_band = trapezoid integral over [f_1, f_n],
///
/// 0 when V_band + V_out is not > 0 (no variance). V_out, the variance outside the band:
/// - analyse_speed (InputResponse::cutoff_share): the trapezoid integral of the model's own
///   PSD over outside_band_ranges(f_1, f_n), i.e. over [f_1/100, f_1] and [f_n, 10 f_n]:
///   the share of the variance between f_1/100 and 10 f_n that lies outside the band;
/// - band_cutoff_share(f, psd), when only the band's samples exist: power-law tails
///   extrapolated to 0 and infinity (see there).
/// For a power law S = S_1 (f/f_1)^p the two estimates are related: the range below holds
/// S_1 f_1 (1 - 100^-(p+1)) / (p+1), the range above S_n f_n (1 - 10^(p+1)) / (-p-1) (up
/// to the trapezoid rule's error), the tails of band_cutoff_share cut at f_1/100 and 10 f_n.
inline double cutoff_share(double band_variance, double outside_variance) noexcept {
    const double total = band_variance + outside_variance;
    return total > 0 ? outside_variance / total : 0.0;
}

/// @brief A log-spaced range of frequencies: log_grid(from_hz, to_hz, points).
struct FrequencyRange {
    double from_hz;
    double to_hz;
    std::size_t points;
};

/// @brief Where analyse_speed evaluates the variance outside the band [f_1, f_n]: two
/// decades below, [f_1/100, f_1] on 41 points, and one decade above, [f_n, 10 f_n] on 21
/// points (20 per decade, log spaced; each range includes its band end).
inline std::array<FrequencyRange, 2> outside_band_ranges(double f1_hz, double fn_hz) noexcept {
    return {{{f1_hz / 100, f1_hz, 41}, {fn_hz, 10 * fn_hz, 21}}};
}

/// @brief cutoff_share of a PSD known only on the band: V_out from power-law tails.
/// Each tail is extrapolated as the power law S ~ f^p fitted (log-log) through the end
/// points (f_1 and the first point at or beyond 1.5 f_1; likewise at the top):
/// below f_1 it holds S_1 f_1 / (p + 1) when p > -1, above f_n S_n f_n / (-p - 1) when
/// p < -1; otherwise the variance outside the band is unbounded and the share is 1.
/// @return V_out / (V_band + V_out): 0 = nothing cut off, 1 = the band misses most of it
FR9DOF_API double band_cutoff_share(const std::vector<double>& f_hz, const std::vector<double>& psd);

}  // namespace fr9dof
