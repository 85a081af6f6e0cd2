/// @file frequency_grid.hpp
/// @brief Frequency grids [Hz]: FR9DOF's and general logarithmic and linear ones.
///
/// FR9DOF's grid (listing lines 00133000-00146000): f_1 = FSTART; FSTEP points per
/// decade for the first decade, f_{k+1} = f_k 10^(1/FSTEP); then f_{k+1} = f_k 10^(0.5/FSTEP)
/// up to and including the first point above FSTOP. The original computed it in single
/// precision; this one is double (the top point differs in the 5th digit).
#pragma once

#include <cstddef>
#include <vector>

#include "fr9dof/export.hpp"

namespace fr9dof {

/// Upper bound on the number of frequency points of any grid (memory guard).
inline constexpr std::size_t kMaxFrequencyPoints = 1'000'000;

/// @brief FR9DOF's grid. @param[in] fstart [Hz] > 0 @param[in] points_per_decade >= 1
/// @param[in] fstop [Hz] > fstart @param[in] max_points limit (FR9DOF: 198)
/// @throws InvalidParameter on bad arguments or when more than max_points would be needed
FR9DOF_API std::vector<double> fr9dof_grid(double fstart, int points_per_decade, double fstop,
                                std::size_t max_points = kMaxFrequencyPoints);

/// @brief n points logarithmically spaced from f0 to f1 inclusive [Hz]. @throws InvalidParameter
FR9DOF_API std::vector<double> log_grid(double f0, double f1, std::size_t n);

/// @brief n points linearly spaced from f0 to f1 inclusive [Hz]. @throws InvalidParameter
FR9DOF_API std::vector<double> linear_grid(double f0, double f1, std::size_t n);

/// @brief Checks a user grid: finite, > 0, strictly increasing, size within limit. @throws InvalidParameter
FR9DOF_API void validate_grid(const std::vector<double>& f_hz);

}  // namespace fr9dof
