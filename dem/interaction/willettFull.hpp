#pragma once
// Capillary bridge force, the full closed-form approximation of Willett, Adans, Johnson
// and Seville 2000 ("Capillary bridges between two spherical bodies", Langmuir 16:9396,
// appendix), fitted to numerical solutions of the Laplace-Young equation for equal
// spheres, 0 <= theta <= 50 deg (in radians in the fit), 1e-5 <= V/R^3 <= 0.1:
//   F* = F / (2 pi R gamma),   ln F* = f1 - f2 exp(f3 ln S+ + f4 (ln S+)^2),
//   S+ = (s/2) sqrt(R/V)  (half-separation scaled),  f1..f4 polynomials in ln(V/R^3)
//   with theta-dependent coefficients (see willettFull.cpp).
// For s -> 0 the exponential vanishes (f4 < 0 in the fit's range) and F* -> exp(f1);
// during a contact the bridge acts with that value (if it acts in an overlap at all:
// bridgeForceActs, ruptureDistance.hpp).
namespace wetgran::dem {

// Precomputed f1..f4 for one (V/R^3, theta): the force then costs one exp and one log.
struct WillettFullCoefficients {
  double f1 = 0, f2 = 0, f3 = 0, f4 = 0;
};

WillettFullCoefficients willettFullCoefficients(double bridgeVolume, double radius,
                                                double contactAngleRad);

double willettFull(double gap, double radius, double surfaceTension, double bridgeVolume,
                   const WillettFullCoefficients& c);

// Convenience form computing the coefficients on each call.
double willettFull(double gap, double radius, double surfaceTension, double bridgeVolume,
                   double contactAngleRad);

}  // namespace wetgran::dem
