#include <Eigen/Core>

#include "fr9dof/fr9dof.hpp"

#ifndef FR9DOF_VERSION_STRING
#define FR9DOF_VERSION_STRING "0.0.0"
#endif

namespace fr9dof {

std::string version_string() { return FR9DOF_VERSION_STRING; }

std::string dependency_versions() {
    return "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
           std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION);
}

}  // namespace fr9dof
