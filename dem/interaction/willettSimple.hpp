#pragma once
// Capillary bridge force, the simple closed form of Willett et al. 2000 used by the
// paper (Eq. 11):
//   f_c = 2 pi gamma R cos(theta) / (1 + 1.05 s^ + 2.5 s^^2),  s^ = s sqrt(R/V_b),
// s the surface gap (s = -delta), attractive along the normal. During a contact
// (s <= 0) the bridge acts with its value at s = 0.
#include <cmath>

namespace wetgran::dem {

inline double willettSimple(double gap, double radius, double surfaceTension,
                            double cosContactAngle, double bridgeVolume) {
  const double s = gap > 0.0 ? gap : 0.0;
  const double sHat = s * std::sqrt(radius / bridgeVolume);
  return 2.0 * M_PI * surfaceTension * radius * cosContactAngle /
         (1.0 + 1.05 * sHat + 2.5 * sHat * sHat);
}

}  // namespace wetgran::dem
