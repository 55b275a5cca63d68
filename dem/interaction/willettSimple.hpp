#pragma once
// Capillary bridge force, the simple closed form of Willett et al. 2000 used by the
// paper (Eq. 11):
//   f_c = 2 pi gamma R cos(theta) / (1 + 1.05 s^ + 2.5 s^^2),  s^ = s sqrt(R/V_b),
// s the surface gap (s = -delta), attractive along the normal. During a contact
// (s <= 0) the bridge acts with its value at s = 0, the paper's text; whether it acts
// in an overlap at all is the key bridge_during_overlap (bridgeForceActs). Parameters
// and reach: the liquid bridge's (ruptureDistance.hpp). Vectorised in the pair kernel.
#include <algorithm>
#include <cmath>

namespace wetgran::dem {

// `radiusOverVolume` is R / V_b: the pair kernel passes R * (1/V_b) with 1/V_b
// precomputed, the scalar callers R / V_b (each keeps the bits it had before the laws
// were given one source).
inline double willettSimpleForce(double gap, double radius, double surfaceTension,
                                 double cosContactAngle, double radiusOverVolume) {
  const double sHat = std::max(gap, 0.0) * std::sqrt(radiusOverVolume);
  return 2.0 * M_PI * surfaceTension * radius * cosContactAngle /
         (1.0 + 1.05 * sHat + 2.5 * sHat * sHat);
}

// Convenience form for equal spheres of radius R (tests, the capillary validation).
inline double willettSimple(double gap, double radius, double surfaceTension,
                            double cosContactAngle, double bridgeVolume) {
  return willettSimpleForce(gap, radius, surfaceTension, cosContactAngle, radius / bridgeVolume);
}

}  // namespace wetgran::dem
