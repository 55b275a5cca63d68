#include "dem/geometry/particleRadius.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wetgran::dem {

std::vector<double> drawRadii(const MaterialParameters& mat, std::size_t count, std::mt19937_64& rng) {
  const double r0 = 0.5 * mat.diameter;
  std::vector<double> r(count, r0);
  const double p = mat.polydispersity;
  if (mat.distribution == RadiusDistribution::monodisperse || p == 0.0) return r;
  if (p < 0.0) throw std::invalid_argument("material: polydispersity must be >= 0");
  // Our own transforms of uniform deviates: reproducible across standard libraries.
  auto uniform = [&rng]() { return (double(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0); };
  for (double& x : r) {
    if (mat.distribution == RadiusDistribution::uniform) {
      x = r0 * (1.0 + p * (2.0 * uniform() - 1.0));
    } else {
      // Box-Muller; mean of R kept at r0: mu = ln r0 - sigma^2 / 2.
      const double g = std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * M_PI * uniform());
      x = r0 * std::exp(p * g - 0.5 * p * p);
    }
    x = std::clamp(x, 0.5 * r0, 2.0 * r0);
  }
  return r;
}

double meanCubedRadius(const MaterialParameters& mat) {
  const double r0 = 0.5 * mat.diameter, p = mat.polydispersity;
  if (mat.distribution == RadiusDistribution::uniform)
    return r0 * r0 * r0 * (1.0 + p * p);  // <(1 + p u)^3>, u uniform in [-1, 1]
  if (mat.distribution == RadiusDistribution::logNormal)
    return r0 * r0 * r0 * std::exp(3.0 * p * p);  // <exp(3 sigma g - 3 sigma^2/2)>
  return r0 * r0 * r0;
}

double smallestRadius(const MaterialParameters& mat) {
  const double r0 = 0.5 * mat.diameter, p = mat.polydispersity;
  if (mat.distribution == RadiusDistribution::monodisperse || p == 0.0) return r0;
  if (mat.distribution == RadiusDistribution::uniform) return std::max(0.5 * r0, r0 * (1.0 - p));
  return 0.5 * r0;
}

double largestRadius(const MaterialParameters& mat) {
  const double r0 = 0.5 * mat.diameter, p = mat.polydispersity;
  if (mat.distribution == RadiusDistribution::monodisperse || p == 0.0) return r0;
  if (mat.distribution == RadiusDistribution::uniform) return std::min(2.0 * r0, r0 * (1.0 + p));
  return 2.0 * r0;
}

}  // namespace wetgran::dem
