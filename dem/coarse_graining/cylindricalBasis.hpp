#pragma once
// The local cylindrical basis (e_r, e_phi, e_z) at a point of the split-bottom cell,
// whose axis is the z axis through the origin. All coarse-grained vectors and tensors
// are expressed in it (paper 4.1: "all tensors in cylindrical coordinates"), so that
// averaging over phi is meaningful: u_phi and sigma_rphi keep their meaning around the ring.
#include <cmath>

#include <Eigen/Core>

#include "dem/core/vector.hpp"

namespace wetgran::dem::cg {

using Mat3 = Eigen::Matrix3d;

// Rows are e_r, e_phi, e_z in Cartesian components, so Q * v gives (v_r, v_phi, v_z)
// and Q * T * Q^T gives a tensor's components in the local basis.
inline Mat3 cylindricalBasis(const Vec3& x) {
  const double r = std::hypot(x.x(), x.y());
  // On the axis the basis is undefined; any orthonormal choice will do (no cell lies there).
  const double c = r > 0.0 ? x.x() / r : 1.0;
  const double s = r > 0.0 ? x.y() / r : 0.0;
  Mat3 q;
  q << c, s, 0.0,
      -s, c, 0.0,
      0.0, 0.0, 1.0;
  return q;
}

inline double radialCoordinate(const Vec3& x) { return std::hypot(x.x(), x.y()); }

}  // namespace wetgran::dem::cg
