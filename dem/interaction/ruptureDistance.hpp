#pragma once
// The liquid bridge common to the capillary laws (willettSimple.hpp, willettFull.hpp):
// its parameters, its reach, and whether its force acts during an overlap. A bridge
// forms when two particles touch and ruptures beyond the rupture distance (paper
// Eq. 12; Willett et al. 2000, Langmuir 16:9396, Eq. 15):
//   s_crit = R (1 + theta/2) [ (V_b/R^3)^(1/3) + 0.1 (V_b/R^3)^(2/3) ],  theta in radians,
// or, rearranged so that per pair only a division remains (the pair kernel's form),
//   s_crit(R) = A + B / R,  A = (1 + theta/2) V_b^(1/3),  B = (1 + theta/2) 0.1 V_b^(2/3).
// The two forms are the same Eq. 12 rounded differently: the engine uses the second,
// the equal-sphere checks (capillary validation, tests) the first.
// The reach of a capillary law (how far beyond touching it acts, cf. MercuryDPM's
// getInteractionDistance) is s_crit of the smallest particle.
#include <cmath>

namespace wetgran::dem {

struct LiquidBridgeParameters {
  double surfaceTension = 20.6e-3;  // gamma [N/m]
  double contactAngle = 0.0;        // theta [rad] (TOML key contact_angle_deg)
  double bridgeVolume = 42e-12;     // V_b [m^3] (42 nl)
  // Whether the bridge force acts while the particles overlap (bridgeForceActs below;
  // TOML key bridge_during_overlap).
  bool duringOverlap = true;
};

inline double ruptureDistance(double radius, double bridgeVolume, double contactAngle) {
  const double v = bridgeVolume / (radius * radius * radius);
  const double c = std::cbrt(v);
  return radius * (1.0 + 0.5 * contactAngle) * (c + 0.1 * c * c);
}

// A and B of s_crit(R) = A + B / R.
struct RuptureDistanceCoefficients {
  double a = 0.0, b = 0.0;
};

inline RuptureDistanceCoefficients ruptureDistanceCoefficients(const LiquidBridgeParameters& p) {
  const double v3 = std::cbrt(p.bridgeVolume);
  return {(1.0 + 0.5 * p.contactAngle) * v3, (1.0 + 0.5 * p.contactAngle) * 0.1 * v3 * v3};
}

inline double ruptureDistanceFromCoefficients(double a, double b, double radius) {
  return a + b / radius;
}

// Eq. 12 per pair: a bridge exists during contact (overlap >= 0) and stays, once formed,
// while the gap s = -overlap is within s_crit of the bridge radius (a select, not a
// branch, for the vectorised kernel).
inline bool bridgeIntact(double overlap, bool wasIntact, double a, double b, double bridgeRadius) {
  return (overlap >= 0.0) | (wasIntact & (-overlap <= ruptureDistanceFromCoefficients(a, b, bridgeRadius)));
}

// Whether an intact bridge pulls at this overlap: a factor 1 or 0 (a select, not a
// branch, for the vectorised kernel). The paper's text has the bridge act "during and
// past a contact" (section 3.3): during an overlap with its value at s = 0, then with
// f_c(s) until rupture (duringOverlap, the default). The LIGGGHTS implementation of the
// paper's second author applies it only where r >= R_i + R_j: an overlapping pair then
// feels the springs alone. Either way the bridge forms at contact and is kept until
// s_crit (bridgeIntact); only its force is gated. docs/contact-model.md.
inline double bridgeForceActs(double overlap, bool duringOverlap) {
  return (duringOverlap | !(overlap > 0.0)) ? 1.0 : 0.0;
}

// Effective radius of a bridge between unequal spheres: the harmonic mean
// 2 R_i R_j / (R_i + R_j) (Willett et al. 2000, section on unequal spheres).
inline double bridgeRadius(double ri, double rj) { return 2.0 * ri * rj / (ri + rj); }

// How far beyond touching a bridge reaches: s_crit of the smallest particle.
inline double liquidBridgeReach(const LiquidBridgeParameters& p, double smallestRadius) {
  const RuptureDistanceCoefficients c = ruptureDistanceCoefficients(p);
  return c.a + c.b / smallestRadius;
}

}  // namespace wetgran::dem
