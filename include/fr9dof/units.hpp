/// @file units.hpp
/// @brief Unit systems, physical dimensions and the one place where conversions live.
///
/// The core computes in SI (kg, m, N, s, rad). FR9DOF's inputs and printed outputs are
/// in US customary units (slug, ft, lb, s, rad). A value crosses between the two only
/// through to_si() / from_si() below, with the exact definitions
///   1 ft = 0.3048 m,  1 lbf = 4.4482216152605 N,  1 slug = 1 lbf s^2/ft.
#pragma once

#include <limits>
#include <string_view>

#include "fr9dof/export.hpp"

namespace fr9dof {

/// pi, the library's one definition (C++17 has no std::numbers) [-]. FR9DOF's own 6.2832
/// (w = 6.2832 f, defect D7) is physics of that formulation, not this constant.
/// Write 2 pi as 2 * kPi: doubling is exact, the product the same bits as a 2 pi literal.
inline constexpr double kPi = 3.14159265358979323846;

/// Not a number: the marker of a value not computed or not given (each field says when) [-].
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// @brief The unit system a config, a deck or an output uses.
enum class UnitSystem {
    SI,  ///< kg, m, N, s, rad
    US   ///< FR9DOF's: slug, ft, lb (force), s, rad
};

/// @brief Physical dimension of a parameter or output quantity.
enum class Dimension {
    dimensionless,        ///< [-] (also angles in rad)
    length,               ///< [m] | [ft]
    mass,                 ///< [kg] | [slug]
    inertia,              ///< [kg m^2] | [slug ft^2]
    force,                ///< [N] | [lb]
    force_length,         ///< [N m] | [lb ft]      (e.g. F12)
    force_length2,        ///< [N m^2] | [lb ft^2]  (e.g. F22)
    linear_stiffness,     ///< [N/m] | [lb/ft]
    angular_stiffness,    ///< [N m/rad] | [lb ft/rad]
    linear_damping,       ///< [N s/m] | [lb s/ft]
    angular_damping,      ///< [N m s/rad] | [lb ft s/rad]
    speed,                ///< [m/s] | [ft/s]
    acceleration,         ///< [m/s^2] | [ft/s^2]
    frequency,            ///< [Hz] (same in both systems)
    spatial_frequency,    ///< [rad/m] | [rad/ft]
    alignment_psd_constant,   ///< A_a of eq. (15): [m rad] | [ft rad]
    crosslevel_psd_constant,  ///< A_s of eq. (16): [rad^3/m] | [rad^3/ft]
    length_psd,           ///< [m^2/Hz] | [ft^2/Hz]
    angle_psd,            ///< [rad^2/Hz]
    force_psd,            ///< [N^2/Hz] | [lb^2/Hz]
    length_per_length,    ///< transfer function of a length to a length [m/m] = [-]
    pressure,             ///< [Pa] | [lb/ft^2] (1 psi = 144 lb/ft^2; e.g. Young's modulus)
};

/// @brief Exact definitions of the US customary units in SI.
namespace us {
inline constexpr double foot_m = 0.3048;                     ///< [m]
inline constexpr double pound_force_N = 4.4482216152605;     ///< [N]
inline constexpr double slug_kg = pound_force_N / foot_m;    ///< [kg]
}  // namespace us

/// @brief Multiplier that converts a value of `dim` from `system` to SI.
FR9DOF_API double si_factor(Dimension dim, UnitSystem system) noexcept;

/// @brief value [system units] -> value [SI units].
inline double to_si(double value, Dimension dim, UnitSystem system) noexcept {
    return value * si_factor(dim, system);
}
/// @brief value [SI units] -> value [system units].
inline double from_si(double value, Dimension dim, UnitSystem system) noexcept {
    return value / si_factor(dim, system);
}

/// @brief Unit label of `dim` in `system`, e.g. "lb/ft" or "N/m" (ASCII).
FR9DOF_API std::string_view unit_label(Dimension dim, UnitSystem system) noexcept;

/// @brief "SI" or "US".
FR9DOF_API std::string_view to_string(UnitSystem system) noexcept;

}  // namespace fr9dof
