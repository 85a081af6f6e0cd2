// The ordered nlohmann DOM of the small JSON outputs (modes.json, critical_speed.json,
// sensitivity.json, optimize.json). results.json and ride.json are written without a DOM
// (json_out.hpp). Internal to the I/O library.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>

namespace fr9dof::io::detail {

using ordered_json = nlohmann::ordered_json;

/// x, or null where it is not finite (JSON has no NaN or infinity).
inline ordered_json number_or_null(double x) {
    return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr);
}

}  // namespace fr9dof::io::detail
