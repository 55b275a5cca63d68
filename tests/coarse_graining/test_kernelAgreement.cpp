// Centre-in-volume sums (the paper's Eq. 13-15) and the Gaussian kernel estimate the
// same fields: a Gaussian on a refined grid, summed back over the coarse cells, agrees
// with the coarse centre-in-volume cells, and tends to them as its width shrinks.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/coarse_graining/timeAverage.hpp"
#include "tests/coarse_graining/constructedParticles.hpp"

namespace wetgran::dem::cg {
namespace {

constexpr double Omega = 0.0628;
double bandProfile(double r, double) { return Omega * (0.5 + 0.5 * std::erf((r - 0.04) / 0.008)); }

struct Coarse {
  std::vector<double> phi, omega;
};

// Sums a fine-grid field set back onto cells of `coarse` (whose edges it shares).
Coarse restrictToCoarse(const Fields& fine, const CylindricalGrid& coarse) {
  std::vector<double> solid(coarse.size(), 0.0), omegaSolid(coarse.size(), 0.0);
  for (std::size_t c = 0; c < fine.grid.size(); ++c) {
    const auto cell = coarse.locate(fine.r[c], fine.z[c]);
    if (!cell) continue;
    solid[*cell] += fine.phi[c] * fine.volume[c];
    if (fine.phi[c] > 0.0) omegaSolid[*cell] += fine.omega[c] * fine.phi[c] * fine.volume[c];
  }
  Coarse out;
  for (std::size_t c = 0; c < coarse.size(); ++c) {
    out.phi.push_back(solid[c] / coarse.cellVolume(c));
    out.omega.push_back(omegaSolid[c] / solid[c]);
  }
  return out;
}

TEST(KernelAgreement, GaussOnRefinedGridMatchesCentreInVolume) {
  RunConfig config = test::smallConfig();
  const Snapshot s = test::randomRotatingParticles(config, 100000, 0.02, bandProfile, 21);

  TimeAverage civ(config);
  civ.add(s);
  const Fields coarse = civ.evaluate();

  double previousDifference = 1e9;
  for (double width : {1.0e-3, 0.25e-3}) {
    RunConfig fineConfig = config;
    fineConfig.averaging.kernel = AveragingKernel::gauss;
    fineConfig.averaging.kernelWidth = width;
    fineConfig.averaging.radialCellSize = 1e-3;
    fineConfig.averaging.verticalCellSize = 1e-3;
    TimeAverage gauss(fineConfig);
    gauss.add(s);
    const Coarse g = restrictToCoarse(gauss.evaluate(), coarse.grid);
    double difference = 0.0;
    for (std::size_t c = 0; c < coarse.grid.size(); ++c) {
      EXPECT_NEAR(g.phi[c], coarse.phi[c], 0.03 * coarse.phi[c]) << "cell " << c << " width " << width;
      EXPECT_NEAR(g.omega[c], coarse.omega[c], 0.01 * Omega) << "cell " << c << " width " << width;
      difference += std::abs(g.phi[c] - coarse.phi[c]);
    }
    EXPECT_LT(difference, previousDifference) << "a narrower kernel must come closer to centre-in-volume";
    previousDifference = difference;
  }
  // Both are close to the exact profile as well.
  for (std::size_t c = 0; c < coarse.grid.size(); ++c)
    EXPECT_NEAR(coarse.omega[c], bandProfile(coarse.r[c], 0.0), 0.02 * Omega) << "cell " << c;
}

}  // namespace
}  // namespace wetgran::dem::cg
