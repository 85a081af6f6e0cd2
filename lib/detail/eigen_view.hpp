// Internal to lib/*.cpp: Eigen views of the public plain matrices (include/fr9dof/matrix.hpp).
// The library does its matrix arithmetic in Eigen on unaligned maps of the public types
// (fr9dof/eigen.hpp: as_eigen, to_fixed); Eigen objects never cross the public API.
#pragma once

#include <Eigen/Core>

#include "fr9dof/eigen.hpp"

namespace fr9dof::detail {
using fr9dof::as_eigen;
using fr9dof::to_fixed;
}  // namespace fr9dof::detail
