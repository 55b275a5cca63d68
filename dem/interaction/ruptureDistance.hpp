#pragma once
// Rupture distance of a liquid bridge (paper Eq. 12; Willett et al. 2000, Langmuir
// 16:9396, Eq. 15):
//   s_crit = R (1 + theta/2) [ (V_b/R^3)^(1/3) + 0.1 (V_b/R^3)^(2/3) ],  theta in radians.
#include <cmath>

namespace wetgran::dem {

inline double ruptureDistance(double radius, double bridgeVolume, double contactAngleRad) {
  const double v = bridgeVolume / (radius * radius * radius);
  const double c = std::cbrt(v);
  return radius * (1.0 + 0.5 * contactAngleRad) * (c + 0.1 * c * c);
}

}  // namespace wetgran::dem
