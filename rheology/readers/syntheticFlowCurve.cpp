#include "rheology/readers/syntheticFlowCurve.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace wetgran::rheology {

RheometerData makePowerLawCurves(const std::vector<PowerLawCurve>& curves,
                                 const SyntheticCurveOptions& o) {
  if (o.points < 2 || !(o.gammadotMin > 0.0) || !(o.gammadotMax > o.gammadotMin)) {
    throw std::invalid_argument("synthetic curves: need >= 2 points and 0 < gammadot-min < gammadot-max");
  }
  if (!(o.relativeNoise >= 0.0 && o.relativeNoise < 0.3)) {
    throw std::invalid_argument("synthetic curves: the relative noise must be in [0, 0.3)");
  }
  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), o.seed);
  RheometerData data;
  for (const auto& c : curves) {
    if (!(c.K > 0.0) || !(c.pe > 0.0)) throw std::invalid_argument("synthetic curves: K and p_e must be > 0");
    for (std::size_t k = 0; k < o.points; ++k) {
      const double g = o.gammadotMin * std::pow(o.gammadotMax / o.gammadotMin, double(k) / (o.points - 1));
      const double eta = c.K * std::pow(g, -c.alpha) * (1.0 + o.relativeNoise * gsl_ran_gaussian(rng.get(), 1.0));
      data.gammadot.push_back(g);
      data.eta.push_back(eta);
      data.tau.push_back(eta * g);  // Eq. 1
      data.pe.push_back(c.pe);
      data.line.push_back(0);
    }
  }
  return data;
}

std::string rheometerCsvText(const RheometerData& data, const std::string& comment) {
  std::ostringstream s;
  std::istringstream lines(comment);
  std::string line;
  while (std::getline(lines, line)) s << "# " << line << '\n';
  s << "gammadot_g[1/s],tau_g[Pa],eta_g[Pa s],p_e[Pa]\n";
  char buf[160];
  for (std::size_t i = 0; i < data.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.6g,%.8g,%.8g,%.6g\n", data.gammadot[i], data.tau[i], data.eta[i], data.pe[i]);
    s << buf;
  }
  return s.str();
}

}  // namespace wetgran::rheology
