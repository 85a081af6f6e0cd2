/// @file integrator.hpp
/// @brief Response PSDs (eq. 28) and RMS values by the trapezoid rule over the grid.
///
///   S_q(f) = |T_q(f)|^2 S_input(f),    RMS_q = sqrt( sum_k (f_{k+1}-f_k) (S_k + S_{k+1}) / 2 )
/// as FR9DOF computes it (listing 00247000-00270000). The band [f_1, f_n] is reported,
/// with an estimate of how much variance it leaves out.
#pragma once

#include <vector>

namespace fr9dof {

/// @brief sqrt of the trapezoid integral of psd over f. Sizes must match, >= 2 points.
/// @param[in] f_hz grid [Hz], increasing @param[in] psd values [unit^2/Hz]
/// @return RMS [unit]
double trapezoid_rms(const std::vector<double>& f_hz, const std::vector<double>& psd);

/// @brief Trapezoid integral of psd over f [unit^2].
double trapezoid_integral(const std::vector<double>& f_hz, const std::vector<double>& psd);

/// @brief Estimate of the share of a response's variance outside [f_1, f_n].
/// Each tail is extrapolated as the power law S ~ f^p fitted (log-log) through the end
/// points (f_1 and the first point at or beyond 1.5 f_1; likewise at the top):
/// below f_1 it holds S_1 f_1 / (p + 1) when p > -1, above f_n S_n f_n / (-p - 1) when
/// p < -1; otherwise the variance outside the band is unbounded and the share is 1.
/// @return tails / (band + tails): 0 = nothing cut off, 1 = the band misses most of it
double band_cutoff_share(const std::vector<double>& f_hz, const std::vector<double>& psd);

}  // namespace fr9dof
