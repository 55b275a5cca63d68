#include "dem/interaction/willettFull.hpp"

#include <cmath>

namespace wetgran::dem {

WillettFullCoefficients willettFullCoefficients(double bridgeVolume, double radius,
                                                double contactAngleRad) {
  // Willett et al. 2000, appendix: each coefficient is a polynomial in ln V* whose
  // coefficients are quadratics in theta [rad].
  const double l = std::log(bridgeVolume / (radius * radius * radius));
  const double t = contactAngleRad, t2 = t * t;
  WillettFullCoefficients c;
  c.f1 = (-0.44507 + 0.050832 * t - 1.1466 * t2) + (-0.1119 - 0.000411 * t - 0.1490 * t2) * l +
         (-0.012101 - 0.0036456 * t - 0.01255 * t2) * l * l +
         (-0.0005 - 0.0003505 * t - 0.00029076 * t2) * l * l * l;
  c.f2 = (1.9222 - 0.57473 * t - 1.2918 * t2) + (-0.0668 - 0.1201 * t - 0.22574 * t2) * l +
         (-0.0013375 - 0.0068988 * t - 0.01137 * t2) * l * l;
  c.f3 = (1.268 - 0.01396 * t - 0.23566 * t2) + (0.198 + 0.092 * t - 0.06418 * t2) * l +
         (0.02232 + 0.02238 * t - 0.009853 * t2) * l * l +
         (0.0008585 + 0.001318 * t - 0.00053 * t2) * l * l * l;
  c.f4 = (-0.010703 + 0.073776 * t - 0.34742 * t2) + (0.03345 + 0.04543 * t - 0.09056 * t2) * l +
         (0.0018574 + 0.004456 * t - 0.006257 * t2) * l * l;
  return c;
}

double willettFull(double gap, double radius, double surfaceTension, double bridgeVolume,
                   const WillettFullCoefficients& c) {
  const double scale = 2.0 * M_PI * radius * surfaceTension;
  if (gap <= 0.0) return scale * std::exp(c.f1);  // limit s -> 0 (contact)
  const double sPlus = 0.5 * gap * std::sqrt(radius / bridgeVolume);
  const double ls = std::log(sPlus);
  return scale * std::exp(c.f1 - c.f2 * std::exp(c.f3 * ls + c.f4 * ls * ls));
}

double willettFull(double gap, double radius, double surfaceTension, double bridgeVolume,
                   double contactAngleRad) {
  return willettFull(gap, radius, surfaceTension, bridgeVolume,
                     willettFullCoefficients(bridgeVolume, radius, contactAngleRad));
}

}  // namespace wetgran::dem
