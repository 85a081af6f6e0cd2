/// @file io/creep.hpp
/// @brief Where a study's creep coefficients came from: the four numbers of the config, the
/// manual's eqs. (9)-(12) or Kalker's linear theory (the config's "creep" forms,
/// docs/config.md; the library functions are fr9dof/creep.hpp).
#pragma once

#include <optional>
#include <string>

#include "fr9dof/creep.hpp"

namespace fr9dof::io {

/// @brief A "creep" form of a config ("from": "manual" | "kalker"), its inputs in SI and what
/// it gave. The study's VehicleParams::creep holds the derived coefficients.
struct CreepSource {
    std::string from;               ///< "manual" | "kalker"
    bool static_wheel_load = true;  ///< "wheel_load": "static": the car's static wheel load
    double wheel_load = 0;          ///< P, load on one wheel as used [N]
    double factor = 1;              ///< share of the theory's values [-]
    /// Kalker only: the wheel and rail (the rolling radius is the car's wheelset/rolling_radius).
    std::optional<WheelRailContact> contact;
    /// Kalker only: the ellipse and Kalker's coefficients.
    std::optional<KalkerCreep> kalker;
    CreepCoefficients creep{};      ///< the derived coefficients [SI], factor included
};

struct Study;

/// @brief The study's creep form as the library's CreepForm (with the study's gravity), the
/// one a sweep derives each case's F11..F33 with; nullopt when F11..F33 are four numbers.
std::optional<CreepForm> creep_form(const Study& study);

/// @brief What `fr9dof creep CONFIG` prints: where the study's F11..F33 came from, the wheel
/// load, the contact ellipse (semi-axes, aspect ratio, G, Kalker's C's) for the "kalker"
/// form, the four coefficients in the study's units, and the manual's eqs. (9)-(12) at the
/// car's static wheel load with the ratio of each coefficient to them.
std::string creep_text(const Study& study);

/// @brief The same as one JSON object: "from", "unit_system", "units", "wheel_load",
/// "wheel_load_static", "factor", "f11", "f12", "f22", "f33" (the study's units), "contact"
/// (null unless "kalker"), "manual_at_static_wheel_load" {"wheel_load", "f11".., "ratio"}.
std::string creep_json(const Study& study);

}  // namespace fr9dof::io
