#pragma once
// Vector type used throughout dem/: Eigen's fixed 3-vector (24 bytes, no alignment
// requirement, so it can live in std::vector without aligned allocators).
#include <Eigen/Core>

namespace wetgran::dem {

using Vec3 = Eigen::Vector3d;

}  // namespace wetgran::dem
