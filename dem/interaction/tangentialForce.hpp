#pragma once
// Tangential (friction) force, spring-dashpot with history (paper Eq. 9-10):
//   f_t = -(k_t chi + gamma_t v_t),  |f_t| <= mu_C f_n  (Coulomb).
// chi is the time integral of the tangential relative velocity v_t at the contact
// point, kept per contact. Each step it is first turned into the current tangent plane
// (projection, then rescaled to its old length, so a rigid rotation of the pair keeps
// the stored spring), then incremented by v_t dt. When the trial force exceeds the
// Coulomb limit the force is put on the limit and chi is reset to the spring length
// that gives exactly that force (Luding 2008, Granular Matter 10:235), which makes
// sliding and sticking continuous.
//
// The Coulomb limit uses the mechanical normal force of Eq. 8 only, not the capillary
// attraction; see docs/contact-model.md for why (the linear spring already carries the
// compressive load that the bridge induces).
#include <cmath>

#include <Eigen/Geometry>  // cross products

#include "dem/core/vector.hpp"

namespace wetgran::dem {

// Turns the spring `chi` into the plane normal to `n` keeping its length (Eq. 9).
inline void projectIntoTangentPlane(Vec3& chi, const Vec3& n) {
  const double before = chi.squaredNorm();
  if (before == 0.0) return;
  chi -= chi.dot(n) * n;
  const double after = chi.squaredNorm();
  if (after > 0.0) chi *= std::sqrt(before / after);
}

// One step of Eq. 9-10. `chi` is updated in place; returns the force on i.
// `vt` is the tangential relative velocity of i with respect to j at the contact point.
inline Vec3 tangentialForce(Vec3& chi, const Vec3& n, const Vec3& vt, double dt,
                            double normalForceMagnitude, double stiffness, double damping,
                            double friction) {
  projectIntoTangentPlane(chi, n);
  chi += vt * dt;
  Vec3 f = -stiffness * chi - damping * vt;
  const double limit = friction * std::max(normalForceMagnitude, 0.0);
  const double fsq = f.squaredNorm();
  if (fsq > limit * limit) {
    // Slide: force on the Coulomb limit, spring consistent with it (Eq. 10).
    f *= limit / std::sqrt(fsq);
    chi = stiffness > 0.0 ? Vec3(-(f + damping * vt) / stiffness) : Vec3::Zero();
  }
  return f;
}

}  // namespace wetgran::dem
