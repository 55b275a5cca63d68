// How the averaging blurs a shear band (issue 10, item 4; dem/coarse_graining/bandResolution.hpp):
// the fields of an erf profile of known width W, made of particles, against the closed forms
//   cell value   = the profile averaged over the cell (centre_in_volume), or the profile
//                  convolved with the kernel, i.e. an erf of width sqrt(W^2 + 2 w^2) for a
//                  Gaussian of standard deviation w, averaged over the cell (gauss);
//   fitted width = sqrt(W^2 + 2 s^2), s^2 the variance of the cell's weight (h^2/12 + w^2);
//   gammadot at the band centre = the central difference of those cell values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/coarse_graining/averagingWarnings.hpp"
#include "dem/coarse_graining/bandResolution.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "tests/coarse_graining/constructedParticles.hpp"

namespace wetgran::dem::cg {
namespace {

constexpr double rInner = 0.020, rOuter = 0.060;  // test::smallConfig()

// The band centre R_c: the centre of the cell of size h at r = 40.3 mm (the fits are
// compared with the closed forms for a centre on a cell centre).
double centreFor(double h) { return rInner + (std::floor((0.0403 - rInner) / h) + 0.5) * h; }

// int erf(t/W) dt
double erfIntegral(double t, double width) {
  return t * std::erf(t / width) + width / std::sqrt(test::pi) * std::exp(-t * t / (width * width));
}

// The profile omega/Omega = 1/2 + 1/2 erf((r - R_c)/W) averaged over the cell [r - h/2, r + h/2].
double cellAverage(double r, double h, double width) {
  const double rc = centreFor(h);
  return 0.5 + 0.5 * (erfIntegral(r + 0.5 * h - rc, width) - erfIntegral(r - 0.5 * h - rc, width)) / h;
}

// Particles of equal mass, 200 per cell evenly spaced in r (the cell average is then the
// profile's mean over the cell to ~1e-7), one line per row of cells, turning with the erf profile.
Fields bandFields(double width, double cellSize, AveragingKernel kernel, double kernelWidth) {
  RunConfig config = test::smallConfig();
  config.averaging.radialCellSize = cellSize;
  config.averaging.kernel = kernel;
  config.averaging.kernelWidth = kernelWidth;
  const double Omega = 2.0 * test::pi * config.cell.rotationFrequency;
  const CylindricalGrid grid = CylindricalGrid::fromConfig(config);
  const double bandCentre = centreFor(grid.radialSize());
  Snapshot s;
  for (std::size_t iz = 0; iz < grid.verticalCount(); ++iz)
    for (std::size_t k = 0; k < 200 * grid.radialCount(); ++k) {
      const double r = rInner + (static_cast<double>(k) + 0.5) * grid.radialSize() / 200.0;
      const Vec3 x = test::cylindricalPoint(r, 0.3, grid.centreZ(iz));
      const double omega = Omega * (0.5 + 0.5 * std::erf((r - bandCentre) / width));
      test::addParticle(s, x, omega * Vec3(-x.y(), x.x(), 0.0), 0.1e-3);  // small: phi < 0.1
    }
  TimeAverage average(config);
  average.add(s);
  return average.evaluate();
}

// gammadot in the cell holding the band centre (row 1), over the profile's own there.
std::size_t centreCell(const Fields& f) { return *f.grid.locate(centreFor(f.grid.radialSize()), f.grid.centreZ(1)); }

double centreStrainRateRatio(const Fields& f, double width) {
  const std::size_t c = centreCell(f);
  const double truth = 0.5 * f.r[c] * f.angularVelocity * 0.5 * 2.0 / std::sqrt(test::pi) / width;
  return f.gammadot[c] / truth;
}

TEST(BandResolution, CentreInVolumeCellsWidenTheBandBySixthOfTheirSquare) {
  const double width = 6e-3;
  for (const double h : {1e-3, 2e-3, 3e-3, 4e-3}) {
    const Fields f = bandFields(width, h, AveragingKernel::centreInVolume, 0.0);
    const double hr = f.grid.radialSize();
    // Cell values: the profile's average over the cell.
    for (std::size_t ir = 0; ir < f.grid.radialCount(); ++ir) {
      const std::size_t c = f.grid.index(ir, 1);
      ASSERT_NEAR(f.omega[c] / f.angularVelocity, cellAverage(f.r[c], hr, width), 1e-6) << "h = " << h;
    }
    // gammadot at the centre: the central difference of the cell averages (closed form).
    const std::size_t c = centreCell(f);
    const double exact = 0.5 * f.r[c] * f.angularVelocity *
                         (cellAverage(f.r[c] + hr, hr, width) - cellAverage(f.r[c] - hr, hr, width)) / (2.0 * hr);
    EXPECT_NEAR(f.gammadot[c], exact, 1e-6 * exact);
    const double ratio = centreStrainRateRatio(f, width);
    const ShearBandFit& fit = f.shearBands[1];
    const BandResolution& res = f.bandResolution[1];
    ASSERT_EQ(fit.status, ShearBandStatus::converged);
    std::printf("centre_in_volume h = %.1f mm, W = 6 mm: W_fit = %.4f mm (closed form %.4f), corrected %.4f mm, "
                "gammadot at the centre %.4f of the profile's (closed form %.4f)\n",
                hr * 1e3, fit.width * 1e3, std::sqrt(width * width + hr * hr / 6.0) * 1e3, res.correctedWidth * 1e3,
                ratio, res.centreStrainRateRatio);
    EXPECT_NEAR(fit.width, std::sqrt(width * width + hr * hr / 6.0), 1e-3 * width);  // W^2 + h^2/6
    EXPECT_NEAR(res.correctedWidth, width, 1e-3 * width);
    EXPECT_NEAR(res.centreStrainRateRatio, ratio, 0.015);
    EXPECT_LT(ratio, 1.0 - 0.3 * hr * hr / (width * width));  // low by ~ 5 h^2 / 12 W^2
  }
}

TEST(BandResolution, GaussKernelIsAnErfOfWidthSqrtWSquaredPlusTwoWSquared) {
  // erf(x/W) is the cumulative of a normal of variance W^2/2; convolved with a Gaussian
  // of variance w^2 it is the cumulative of one of variance W^2/2 + w^2: an erf of
  // width sqrt(W^2 + 2 w^2). The cell then averages that.
  const double width = 6e-3, h = 2e-3;
  for (const double w : {0.5e-3, 1e-3, 2e-3}) {
    const Fields f = bandFields(width, h, AveragingKernel::gauss, w);
    const double blurred = std::sqrt(width * width + 2.0 * w * w);
    for (std::size_t ir = 0; ir < f.grid.radialCount(); ++ir) {
      const std::size_t c = f.grid.index(ir, 1);
      // Within 5 w of a wall the kernel is cut and renormalised (kernel.hpp): not a convolution.
      if (f.r[c] - rInner < 5.0 * w || rOuter - f.r[c] < 5.0 * w) continue;
      ASSERT_NEAR(f.omega[c] / f.angularVelocity, cellAverage(f.r[c], f.grid.radialSize(), blurred), 5e-6) << "w = " << w;  // the cut at 5 w
    }
    const ShearBandFit& fit = f.shearBands[1];
    const BandResolution& res = f.bandResolution[1];
    const double ratio = centreStrainRateRatio(f, width);
    std::printf("gauss w = %.1f mm, h = 2 mm, W = 6 mm: W_fit = %.4f mm (closed form %.4f), corrected %.4f mm, "
                "gammadot at the centre %.4f of the profile's (closed form %.4f)\n",
                w * 1e3, fit.width * 1e3, std::sqrt(blurred * blurred + h * h / 6.0) * 1e3, res.correctedWidth * 1e3,
                ratio, res.centreStrainRateRatio);
    EXPECT_NEAR(fit.width, std::sqrt(width * width + 2.0 * w * w + h * h / 6.0), 1e-3 * width);
    EXPECT_NEAR(res.correctedWidth, width, 1e-3 * width);
    EXPECT_NEAR(res.centreStrainRateRatio, ratio, 0.015);
  }
}

TEST(BandResolution, LucyKernelWidensByItsVariance) {
  // Lucy's psi(q) = 5/(4c)(1 + 3q)(1 - q)^3 has variance 2c^2/21; its convolution with the
  // erf is an erf only to second order, as the cell's.
  const double width = 6e-3, h = 2e-3, cut = 3e-3;
  const Fields f = bandFields(width, h, AveragingKernel::lucy, cut);
  EXPECT_NEAR(averagingVariance(AveragingKernel::lucy, cut, h), h * h / 12.0 + 2.0 * cut * cut / 21.0, 1e-18);
  EXPECT_NEAR(f.shearBands[1].width, std::sqrt(width * width + 2.0 * (h * h / 12.0 + 2.0 * cut * cut / 21.0)),
              2e-3 * width);
  EXPECT_NEAR(f.bandResolution[1].correctedWidth, width, 2e-3 * width);
}

TEST(BandResolution, NarrowBandOnLargeCellsIsFlaggedAndSaid) {
  // W = 3 mm on 4 mm cells: gammadot at the centre ~40 % low.
  const Fields coarse = bandFields(3e-3, 4e-3, AveragingKernel::centreInVolume, 0.0);
  for (const BandResolution& res : coarse.bandResolution) {
    EXPECT_EQ(res.status, bandUnresolved);
    EXPECT_LT(res.centreStrainRateRatio, minCentreStrainRateRatio);
  }
  ASSERT_EQ(coarse.warnings.size(), 1u);
  EXPECT_NE(coarse.warnings[0].find("does not resolve the shear band at z = 2, 6, 10, 14, 18 mm"), std::string::npos)
      << coarse.warnings[0];
  EXPECT_NE(coarse.warnings[0].find("4 mm radial cells"), std::string::npos);
  // The same band on 1 mm cells is resolved, and nothing is said.
  const Fields fine = bandFields(3e-3, 1e-3, AveragingKernel::centreInVolume, 0.0);
  for (const BandResolution& res : fine.bandResolution) EXPECT_EQ(res.status, bandResolved);
  EXPECT_TRUE(fine.warnings.empty());
}

TEST(BandResolution, NarrowBandsOfTheBottomOfTheCell) {
  // W ~ 2.4-3 mm next to the split (docs/validation.md: 2.85 mm fitted on 4 mm cells).
  struct Case {
    const char* name;
    double h;
    AveragingKernel kernel;
    double w;
  };
  for (const double width : {2.35e-3, 3e-3})
    for (const Case& k : {Case{"centre_in_volume, 4 mm cells", 4e-3, AveragingKernel::centreInVolume, 0.0},
                          Case{"centre_in_volume, 2 mm cells", 2e-3, AveragingKernel::centreInVolume, 0.0},
                          Case{"gauss w = 0.5 mm, 2 mm cells", 2e-3, AveragingKernel::gauss, 0.5e-3},
                          Case{"gauss w = 1 mm, 2 mm cells", 2e-3, AveragingKernel::gauss, 1e-3}}) {
      const Fields f = bandFields(width, k.h, k.kernel, k.w);
      const ShearBandFit& fit = f.shearBands[1];
      const BandResolution& res = f.bandResolution[1];
      const double ratio = centreStrainRateRatio(f, width);
      std::printf("W = %.2f mm, %s: W_fit = %.3f mm, corrected %.3f mm, gammadot at the centre %.3f of the "
                  "profile's (closed form %.3f), resolution %u\n",
                  width * 1e3, k.name, fit.width * 1e3, res.correctedWidth * 1e3, ratio, res.centreStrainRateRatio,
                  static_cast<unsigned>(res.status));
      ASSERT_EQ(fit.status, ShearBandStatus::converged);
      EXPECT_NEAR(res.correctedWidth, width, 0.025 * width);  // second order in h/W: 2 % at h = 1.7 W
      EXPECT_NEAR(res.centreStrainRateRatio, ratio, 0.1 * ratio);
      EXPECT_EQ(res.status, bandUnresolved);  // none of these resolves gammadot within 10 %
    }
}

TEST(BandResolution, RowsWithoutABandOrNarrowerThanTheBlur) {
  ShearBandFit fit;
  fit.status = ShearBandStatus::converged;
  fit.B = 0.5;
  fit.width = 1e-3;
  fit.errorWidth = 1e-4;
  // W_fit^2 <= 2 s^2: nothing left of the band once the blur is removed.
  const BandResolution none = bandResolution(fit, 0.5e-6, 2e-3);
  EXPECT_TRUE(std::isnan(none.correctedWidth));
  EXPECT_EQ(none.centreStrainRateRatio, 0.0);
  EXPECT_EQ(none.status, bandUnresolved);
  // A wide band: resolved, the error scaled by W_fit / W.
  fit.width = 10e-3;
  const BandResolution wide = bandResolution(fit, 1e-6, 1e-3);
  EXPECT_NEAR(wide.correctedWidth, std::sqrt(100e-6 - 2e-6), 1e-15);
  EXPECT_NEAR(wide.correctedWidthError, 1e-4 * 10e-3 / wide.correctedWidth, 1e-15);
  EXPECT_EQ(wide.status, bandResolved);
  for (const ShearBandStatus status : {ShearBandStatus::tooFewPoints, ShearBandStatus::notConverged,
                                       ShearBandStatus::outsideGap}) {
    fit.status = status;
    EXPECT_EQ(bandResolution(fit, 1e-6, 1e-3).status, noBandFitted);
  }
  // A flat profile (a packing at rest) converges with B ~ 0 and any W: no band.
  fit.status = ShearBandStatus::converged;
  fit.B = 1e-14;
  EXPECT_EQ(bandResolution(fit, 1e-6, 1e-3).status, noBandFitted);
  fit.width = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(bandResolution(fit, 1e-6, 1e-3).centreStrainRateRatio));
}

}  // namespace
}  // namespace wetgran::dem::cg
