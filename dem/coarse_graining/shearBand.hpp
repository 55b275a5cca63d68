#pragma once
// Shear bands of the split-bottom cell (Eq. 21, Fenistein & van Hecke 2003, Luding 2008):
// at each height z the angular velocity profile is fitted by
//   omega(r) / Omega = A + B erf((r - R_c) / W),
// with GSL's trust-region Levenberg-Marquardt (gsl_multifit_nlinear). Without error
// bars the standard errors are sqrt(diag(J^T J)^-1 * chi^2 / (n - 4)), the usual scaling
// when the data carry none. With each cell's time-series error sigma_k of omega/Omega
// (block averaging, blockErrors.hpp) the fit is weighted, w_k = 1/sigma_k^2, and the
// standard errors are sqrt(diag(J^T W J)^-1) times the Birge ratio sqrt(chi^2 / (n - 4))
// where that exceeds one (scatter beyond the error bars, e.g. from the cells' spatial
// correlation, widens them; it never narrows them).
#include <cmath>
#include <cstddef>
#include <vector>

namespace wetgran::dem::cg {

enum class ShearBandStatus : int {
  converged = 0,
  tooFewPoints = 1,   // fewer than 6 usable cells at this height
  notConverged = 2,   // the solver stopped without meeting its tolerances
  outsideGap = 3,     // converged, but R_c lies outside [r_i, r_o]: no band at this height
};

struct ShearBandFit {
  double z = 0.0;            // height of the row of cells [m]
  std::size_t points = 0;    // cells used
  ShearBandStatus status = ShearBandStatus::tooFewPoints;
  double A = 0.0, B = 0.0;   // dimensionless amplitudes (paper: A ~ B ~ 0.5)
  double centre = 0.0;       // R_c [m]
  double width = 0.0;        // W [m], always reported positive
  double errorA = 0.0, errorB = 0.0, errorCentre = 0.0, errorWidth = 0.0;
  double rmsResidual = 0.0;  // of omega/Omega (unweighted)
  bool weighted = false;     // fitted with the cells' errors
};

// A converged fit whose profile changes by less than a tenth of Omega across the band
// (2 |B| < 0.1; the paper has B ~ 0.5) holds no band (a packing at rest or turning as a
// block fits B ~ 1e-14 with any W and R_c). Both the band's resolution (bandResolution:
// noBandFitted) and the shear-band verdict (shearBandVerdict: a failed row) use this.
inline constexpr double minBandAmplitude = 0.05;
inline bool showsBand(const ShearBandFit& fit) {
  return fit.status == ShearBandStatus::converged && std::abs(fit.B) >= minBandAmplitude;
}

// Fits one profile: radii r [m] and omega/Omega at them. rInner, rOuter bound the gap.
// omegaRatioError: the standard errors of omega/Omega; the fit is weighted if it has one
// per point and all are finite and > 0, unweighted otherwise (empty: no errors).
ShearBandFit fitShearBand(const std::vector<double>& r, const std::vector<double>& omegaRatio, double z,
                          double rInner, double rOuter, const std::vector<double>& omegaRatioError = {});

}  // namespace wetgran::dem::cg
