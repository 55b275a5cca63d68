#pragma once
// Torsion resistance (Luding 2008, Granular Matter 10:235, section 2.4): a spring on
// the torsion displacement, the time integral of v_o = R_eff ((omega_i - omega_j).n) n,
// limited by mu_o f_n; torque tau_i = R_eff f_o, tau_j = -R_eff f_o. Zero by default.
// Reach: none beyond touching.
#include <cmath>

#include <Eigen/Geometry>  // cross products

#include "dem/core/vector.hpp"

namespace wetgran::dem {

struct TorsionResistanceParameters {
  double stiffness = 0.0;  // k_o [N/m]; 0 = off (paper)
  double friction = 0.0;   // mu_o, Coulomb-type limit
};

// Updates `spring` (kept along n), returns the torque on i.
inline Vec3 torsionTorque(Vec3& spring, const Vec3& n, const Vec3& relativeOmega,
                          double effectiveRadius, double dt, double normalForceMagnitude,
                          double stiffness, double friction) {
  const Vec3 vo = effectiveRadius * relativeOmega.dot(n) * n;
  spring = spring.dot(n) * n + vo * dt;  // keep it along the current normal
  Vec3 fo = -stiffness * spring;
  const double limit = friction * std::max(normalForceMagnitude, 0.0);
  const double f = fo.norm();
  if (f > limit) {
    fo *= f > 0.0 ? limit / f : 0.0;
    spring = stiffness > 0.0 ? Vec3(-fo / stiffness) : Vec3::Zero();
  }
  return effectiveRadius * fo;
}

}  // namespace wetgran::dem
