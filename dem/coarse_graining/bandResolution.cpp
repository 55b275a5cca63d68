#include "dem/coarse_graining/bandResolution.hpp"

#include <cmath>
#include <limits>

namespace wetgran::dem::cg {

double averagingVariance(AveragingKernel kernel, double kernelWidth, double cellSize) {
  const double cell = cellSize * cellSize / 12.0;  // uniform over the cell
  switch (kernel) {
    case AveragingKernel::centreInVolume: return cell;
    case AveragingKernel::gauss: return cell + kernelWidth * kernelWidth;
    // psi(q) = 5/(4c) (1 + 3q)(1 - q)^3: int x^2 psi dx = (5/2) c^2 int_0^1 q^2 (1 + 3q)(1 - q)^3 dq
    // = (5/2) c^2 (4/105) = 2c^2/21.
    case AveragingKernel::lucy: return cell + 2.0 * kernelWidth * kernelWidth / 21.0;
  }
  return cell;
}

BandResolution bandResolution(const ShearBandFit& fit, double variance, double cellSize) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BandResolution res{nan, nan, nan, noBandFitted};
  if (!std::isfinite(fit.width)) return res;
  const double fitted2 = fit.width * fit.width;
  const double true2 = fitted2 - 2.0 * variance;  // W_fit^2 = W^2 + 2 s^2
  if (true2 > 0.0) {
    res.correctedWidth = std::sqrt(true2);
    res.correctedWidthError = fit.width / res.correctedWidth * fit.errorWidth;  // dW = W_fit dW_fit / W
    res.centreStrainRateRatio = res.correctedWidth / std::sqrt(fitted2 + 2.0 * cellSize * cellSize / 3.0);
  } else {
    res.centreStrainRateRatio = 0.0;  // no wider than the averaging itself: nothing resolved
  }
  if (showsBand(fit))
    res.status = res.centreStrainRateRatio >= minCentreStrainRateRatio ? bandResolved
                                                                       : bandUnresolved;
  return res;
}

}  // namespace wetgran::dem::cg
