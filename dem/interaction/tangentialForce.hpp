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
//
// Stateless functions of scalars, written as the vectorised pair kernel needs them
// (no branches: selects; 1e-300 keeps 0/0 out of the lanes that are not in contact);
// the kernel, the planar walls, the rolling spring and the contact records all call
// them, so they evaluate the same expressions. Reach: none beyond touching.
#include <algorithm>
#include <cmath>

namespace wetgran::dem {

struct TangentialSpringParameters {
  double stiffness = 12.0;    // k_t [N/m]
  double damping = 0.5e-3;    // gamma_t [kg/s]
  double friction = 0.01;     // mu_C (Eq. 10)
};

// 1/k_t, or 0 for no spring (then the spring on the limit is 0).
inline double inverseStiffness(double stiffness) { return stiffness > 0.0 ? 1.0 / stiffness : 0.0; }

// Eq. 9: turns the spring (cx, cy, cz) into the plane normal to n keeping its length,
// then integrates v_t over dt.
inline void advanceTangentialSpring(double& cx, double& cy, double& cz, double nx, double ny,
                                    double nz, double vtx, double vty, double vtz, double dt) {
  const double before = cx * cx + cy * cy + cz * cz;
  const double cn = cx * nx + cy * ny + cz * nz;
  cx -= cn * nx;
  cy -= cn * ny;
  cz -= cn * nz;
  const double after = cx * cx + cy * cy + cz * cz;
  const double keep = std::sqrt(before / (after + 1e-300));
  cx = cx * keep + vtx * dt;
  cy = cy * keep + vty * dt;
  cz = cz * keep + vtz * dt;
}

// Eq. 9: the spring-dashpot force of spring chi at tangential velocity v_t, one component.
inline double tangentialSpringDashpot(double stiffness, double spring, double damping, double vt) {
  return -stiffness * spring - damping * vt;
}

// Eq. 10: the limit mu f_n of the mechanical normal force (none when it pulls).
inline double coulombLimit(double friction, double normalForce) {
  return friction * std::max(normalForce, 0.0);
}

// Eq. 10: the factor that puts a force of squared length `forceSq` on the limit
// (1 while it sticks).
inline double coulombScale(double forceSq, double limit) {
  return std::min(1.0, limit / std::sqrt(forceSq + 1e-300));
}

// How a sliding contact's spring is recovered from the limited force,
// chi = -(f + gamma_t v_t) / k_t: the pair kernel multiplies by 1/k_t (precomputed,
// vectorised); the scalar callers (planar walls, rolling) divide. The two round
// differently, and each call site keeps the bits it had when the law was given one
// source (issue 9); with k_t = 0 both give chi = 0.
enum class SpringOnLimit { multiplyInverse, divide };

// Eq. 9-10, one step: the spring (cx, cy, cz) is advanced and, when the contact
// slides, reset to the length that gives the limited force; (fx, fy, fz) is the force
// on i. `invStiffness` = inverseStiffness(stiffness) (read by the multiplyInverse form).
template <SpringOnLimit Form = SpringOnLimit::multiplyInverse>
inline void tangentialSpringForce(double& cx, double& cy, double& cz, double& fx, double& fy,
                                  double& fz, double nx, double ny, double nz, double vtx,
                                  double vty, double vtz, double dt, double normalForce,
                                  double stiffness, double invStiffness, double damping,
                                  double friction) {
  advanceTangentialSpring(cx, cy, cz, nx, ny, nz, vtx, vty, vtz, dt);
  fx = tangentialSpringDashpot(stiffness, cx, damping, vtx);
  fy = tangentialSpringDashpot(stiffness, cy, damping, vty);
  fz = tangentialSpringDashpot(stiffness, cz, damping, vtz);
  const double limit = coulombLimit(friction, normalForce);
  const double fsq = fx * fx + fy * fy + fz * fz;
  const bool slide = fsq > limit * limit;
  const double scale = coulombScale(fsq, limit);
  fx *= scale;
  fy *= scale;
  fz *= scale;
  if constexpr (Form == SpringOnLimit::multiplyInverse) {
    cx = slide ? -(fx + damping * vtx) * invStiffness : cx;
    cy = slide ? -(fy + damping * vty) * invStiffness : cy;
    cz = slide ? -(fz + damping * vtz) * invStiffness : cz;
  } else if (slide) {
    const bool spring = stiffness > 0.0;
    cx = spring ? -(fx + damping * vtx) / stiffness : 0.0;
    cy = spring ? -(fy + damping * vty) / stiffness : 0.0;
    cz = spring ? -(fz + damping * vtz) / stiffness : 0.0;
  }
}

}  // namespace wetgran::dem
