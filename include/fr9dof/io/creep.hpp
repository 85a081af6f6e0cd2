/// @file io/creep.hpp
/// @brief Where a study's creep coefficients came from: the four numbers of the config, the
/// manual's eqs. (9)-(12) or Kalker's linear theory (the config's "creep" forms,
/// docs/config.md, held as Study::creep_form; the library functions are fr9dof/creep.hpp).
#pragma once

#include <string>

#include "fr9dof/creep.hpp"
#include "fr9dof/export.hpp"

namespace fr9dof::io {

struct Study;

/// @brief What `fr9dof creep CONFIG` prints: where the study's F11..F33 came from, the wheel
/// load, the contact ellipse (semi-axes, aspect ratio, G, Kalker's C's) for the "kalker"
/// form, the four coefficients in the study's units, and the manual's eqs. (9)-(12) at the
/// car's static wheel load with the ratio of each coefficient to them.
FR9DOF_IO_API std::string creep_text(const Study& study);

/// @brief The same as one JSON object: "from", "unit_system", "units", "wheel_load",
/// "wheel_load_static", "factor", "f11", "f12", "f22", "f33" (the study's units), "contact"
/// (null unless "kalker"), "manual_at_static_wheel_load" {"wheel_load", "f11".., "ratio"}.
FR9DOF_IO_API std::string creep_json(const Study& study);

}  // namespace fr9dof::io
