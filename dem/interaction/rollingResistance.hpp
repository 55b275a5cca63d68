#pragma once
// Rolling resistance (Luding 2008, Granular Matter 10:235, section 2.3): a spring on
// the rolling displacement, the time integral of the rolling velocity
//   v_r = -R_eff (omega_i - omega_j) x n,
// kept in the tangent plane like chi and limited by mu_r f_n with the tangential law's
// functions (tangentialForce.hpp, no dashpot). It produces no force, only the torques
// tau_i = -R_eff n x f_r, tau_j = +R_eff n x f_r (so the pair's total angular momentum
// is conserved). Zero by default (paper section 3.2). Reach: none beyond touching.
#include <Eigen/Geometry>  // cross products

#include "dem/core/vector.hpp"
#include "dem/interaction/tangentialForce.hpp"

namespace wetgran::dem {

struct RollingResistanceParameters {
  double stiffness = 0.0;  // k_r [N/m]; 0 = off (paper)
  double friction = 0.0;   // mu_r, Coulomb-type limit
};

// Updates `spring`, returns the torque on i.
inline Vec3 rollingTorque(Vec3& spring, const Vec3& n, const Vec3& relativeOmega,
                          double effectiveRadius, double dt, double normalForce,
                          double stiffness, double friction) {
  const Vec3 vr = -effectiveRadius * relativeOmega.cross(n);
  Vec3 fr;
  tangentialSpringForce<SpringOnLimit::divide>(
      spring.x(), spring.y(), spring.z(), fr.x(), fr.y(), fr.z(), n.x(), n.y(), n.z(), vr.x(),
      vr.y(), vr.z(), dt, normalForce, stiffness, 0.0, 0.0, friction);
  return -effectiveRadius * n.cross(fr);
}

}  // namespace wetgran::dem
