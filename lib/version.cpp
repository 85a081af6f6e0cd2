#include <Eigen/Core>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "fr9dof/fr9dof.hpp"

#ifndef FR9DOF_VERSION_STRING
#define FR9DOF_VERSION_STRING "0.0.0"
#endif

namespace fr9dof {

std::string version_string() { return FR9DOF_VERSION_STRING; }

std::string dependency_versions() {
    return fmt::format("Eigen {}.{}.{}, fmt {}.{}.{}, nlohmann_json {}.{}.{}", EIGEN_WORLD_VERSION,
                       EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, FMT_VERSION / 10000,
                       FMT_VERSION / 100 % 100, FMT_VERSION % 100, NLOHMANN_JSON_VERSION_MAJOR,
                       NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH);
}

}  // namespace fr9dof
