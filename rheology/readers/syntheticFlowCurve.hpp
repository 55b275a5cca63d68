#pragma once
// Synthetic rheometer flow curves made from published power-law parameters (paper
// Table 1): eta_g = K gammadot_g^-alpha (Eq. 2) at log-spaced shear rates, times
// (1 + s eps) with eps standard normal — multiplicative scatter of relative size s.
// GSL's MT19937 and Box-Muller give the same numbers on every platform for a seed,
// which std::normal_distribution does not promise. These are made-up curves for
// examples and tests, not measurements.
#include <string>
#include <vector>

#include "rheology/readers/rheometerCsv.hpp"

namespace wetgran::rheology {

struct PowerLawCurve {
  double K = 0.0;      // [Pa s] at 1 1/s
  double alpha = 0.0;  // [-]
  double pe = 0.0;     // external pressure [Pa]
};

struct SyntheticCurveOptions {
  double gammadotMin = 0.4;  // [1/s], paper Table 1's fit range
  double gammadotMax = 200.0;
  std::size_t points = 30;   // per curve
  double relativeNoise = 0.05;
  unsigned long seed = 1;
};

RheometerData makePowerLawCurves(const std::vector<PowerLawCurve>& curves,
                                 const SyntheticCurveOptions& options);

// The CSV text of `data` in wetgran's rheometer format (gammadot_g, tau_g, eta_g, p_e),
// with `comment` as leading '#' lines.
std::string rheometerCsvText(const RheometerData& data, const std::string& comment);

}  // namespace wetgran::rheology
