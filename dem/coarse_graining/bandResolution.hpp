#pragma once
// How well the averaging resolves a shear band (issue 10, item 4). A cell's ω is not the
// material's own profile at the cell centre but its average over the cell and the kernel,
// so the width W fitted with Eq. 21 comes out wider than the band, and the strain rate of
// Eq. 16 (central differences of ω) lower at its centre.
//
// Along r the averaging weight of a cell is the cell itself (uniform over its width h,
// variance h^2/12) for centre_in_volume, and the cell's integral of the kernel for a smooth
// one, i.e. the cell convolved with the kernel: variance s^2 = h^2/12 + s_k^2 with
// s_k^2 = w^2 for a Gaussian of standard deviation w and 2c^2/21 for Lucy of cut-off c.
// erf(x/W) is the cumulative distribution of a normal one of variance W^2/2, so the
// profile averaged with a weight of variance s^2 is an erf of width
//     W_fit^2 = W^2 + 2 s^2                                       (blur of the width)
// exactly for a Gaussian weight (normal convolved with normal) and to second order in
// h/W for the cell. The central difference over 2h averages dω/dr once more over a box
// of width 2h (variance h^2/3); dω/dr is a Gaussian of variance W^2/2, so at its peak
//     gammadot_grid / gammadot = W / sqrt(W^2 + 2 s^2 + 2 h^2/3)  (strain rate at the centre)
// when the band centre lies on a cell centre (lower when it lies between two).
// Tested against the fields of constructed profiles (test_bandResolution).
#include "common/fieldsLayout.hpp"
#include "dem/coarse_graining/shearBand.hpp"
#include "dem/config/parameters.hpp"

namespace wetgran::dem::cg {

// Codes of a row's resolution, declared with the fields file's layout for its writer and
// its reader: bandResolved, bandUnresolved (cells too large for this W), noBandFitted.
using fieldsLayout::BandResolutionCode;
using fieldsLayout::bandResolved;
using fieldsLayout::bandUnresolved;
using fieldsLayout::noBandFitted;

// The lowest ratio gammadot_grid / gammadot at the band centre a resolved band has.
inline constexpr double minCentreStrainRateRatio = 0.9;
// A row without a band (shearBand.hpp, showsBand: not converged, R_c outside the gap, or
// a flat profile, |B| < minBandAmplitude) has nothing to resolve: noBandFitted.

struct BandResolution {
  double correctedWidth;         // W = sqrt(W_fit^2 - 2 s^2) [m]; NaN if W_fit^2 <= 2 s^2
  double correctedWidthError;    // its standard error, from W_fit's [m]
  double centreStrainRateRatio;  // gammadot_grid / gammadot at the band centre (closed form)
  BandResolutionCode status;
};

// s^2 [m^2]: the variance of the averaging weight of a cell of size `cellSize` along one axis.
double averagingVariance(AveragingKernel kernel, double kernelWidth, double cellSize);

// The resolution of one row's fit on cells of radial size `cellSize` with weight variance `variance`.
BandResolution bandResolution(const ShearBandFit& fit, double variance, double cellSize);

}  // namespace wetgran::dem::cg
