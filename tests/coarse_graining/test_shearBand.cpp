// Eq. 21: the erf fit recovers the centre R_c and width W of a shear band.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dem/coarse_graining/shearBand.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "tests/coarse_graining/constructedParticles.hpp"

namespace wetgran::dem::cg {
namespace {

TEST(ShearBand, RecoversCentreAndWidthOfNoisyProfileWithin2Percent) {
  // The paper's geometry: 24 cells of 4 mm between r_i = 14.7 mm and r_o = 110 mm.
  const double ri = 0.0147, ro = 0.110, rc = 0.072, w = 0.011;
  std::size_t within = 0, trials = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.005);  // 0.5 % of Omega per cell
    std::vector<double> r, y;
    for (int k = 0; k < 24; ++k) {
      r.push_back(ri + (k + 0.5) * (ro - ri) / 24.0);
      y.push_back(0.5 + 0.5 * std::erf((r.back() - rc) / w) + noise(rng));
    }
    const ShearBandFit fit = fitShearBand(r, y, 0.01, ri, ro);
    ASSERT_EQ(fit.status, ShearBandStatus::converged) << "seed " << seed;
    EXPECT_NEAR(fit.centre, rc, 0.02 * rc) << "seed " << seed;
    EXPECT_NEAR(fit.width, w, 0.02 * w) << "seed " << seed;
    EXPECT_NEAR(fit.A, 0.5, 0.02);
    EXPECT_NEAR(fit.B, 0.5, 0.02);
    EXPECT_GT(fit.errorCentre, 0.0);
    EXPECT_GT(fit.errorWidth, 0.0);
    // The standard errors are honest: the truth lies within 3 of them nearly always.
    ++trials;
    if (std::abs(fit.centre - rc) < 3 * fit.errorCentre && std::abs(fit.width - w) < 3 * fit.errorWidth) ++within;
  }
  EXPECT_GE(within, trials - 1);
}

// Cells with errors of 0.2 % and 2 % of Omega in turn: the weighted fit (w = 1/sigma^2)
// scatters less than the unweighted one, and its standard errors are the scatter.
TEST(ShearBand, WeightedByTheCellsErrorsScattersLessWithHonestErrors) {
  const double ri = 0.0147, ro = 0.110, rc = 0.072, w = 0.011;
  std::vector<double> weighted, unweighted, reported;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    std::vector<double> r, y, e;
    for (int k = 0; k < 24; ++k) {
      r.push_back(ri + (k + 0.5) * (ro - ri) / 24.0);
      e.push_back(k % 2 ? 0.002 : 0.02);
      y.push_back(0.5 + 0.5 * std::erf((r.back() - rc) / w) + e.back() * normal(rng));
    }
    const ShearBandFit a = fitShearBand(r, y, 0.01, ri, ro, e), b = fitShearBand(r, y, 0.01, ri, ro);
    ASSERT_EQ(a.status, ShearBandStatus::converged) << seed;
    EXPECT_TRUE(a.weighted);
    EXPECT_FALSE(b.weighted);
    weighted.push_back(a.centre);
    unweighted.push_back(b.centre);
    reported.push_back(a.errorCentre);
  }
  const auto spread = [](const std::vector<double>& v) {
    double m = 0.0, s = 0.0;
    for (double x : v) m += x / double(v.size());
    for (double x : v) s += (x - m) * (x - m) / double(v.size() - 1);
    return std::sqrt(s);
  };
  double meanReported = 0.0;
  for (double x : reported) meanReported += x / double(reported.size());
  EXPECT_LT(spread(weighted), 0.7 * spread(unweighted));
  EXPECT_NEAR(meanReported / spread(weighted), 1.0, 0.2);
  // A point without an error: the row is fitted unweighted.
  std::vector<double> r, y, e;
  for (int k = 0; k < 24; ++k) {
    r.push_back(ri + (k + 0.5) * (ro - ri) / 24.0);
    y.push_back(0.5 + 0.5 * std::erf((r.back() - rc) / w));
    e.push_back(k == 3 ? NAN : 0.01);
  }
  EXPECT_FALSE(fitShearBand(r, y, 0.01, ri, ro, e).weighted);
}

TEST(ShearBand, ReportsPositiveWidthAndFlagsBadRows) {
  std::vector<double> r, y;
  for (int k = 0; k < 20; ++k) {
    r.push_back(0.02 + 0.002 * k);
    y.push_back(0.5 - 0.5 * std::erf((r.back() - 0.04) / 0.005));  // decreasing profile
  }
  const ShearBandFit fit = fitShearBand(r, y, 0.0, 0.02, 0.06);
  EXPECT_EQ(fit.status, ShearBandStatus::converged);
  EXPECT_GT(fit.width, 0.0);
  EXPECT_NEAR(fit.width, 0.005, 1e-6);
  EXPECT_NEAR(fit.B, -0.5, 1e-6);

  const ShearBandFit few = fitShearBand({0.02, 0.03, 0.04}, {0.0, 0.5, 1.0}, 0.0, 0.02, 0.06);
  EXPECT_EQ(few.status, ShearBandStatus::tooFewPoints);
  EXPECT_TRUE(std::isnan(few.centre));
  EXPECT_THROW(fitShearBand({0.02}, {0.0, 1.0}, 0.0, 0.02, 0.06), std::invalid_argument);
}

TEST(ShearBand, FieldsCarryOneFitPerHeightFromTheParticles) {
  // Particles rotating with a band whose centre moves inwards with height.
  RunConfig config = test::smallConfig();
  const double Omega = 2.0 * test::pi * config.cell.rotationFrequency;
  auto centre = [](double z) { return 0.045 - 0.4 * z; };
  auto omega = [&](double r, double z) { return Omega * (0.5 + 0.5 * std::erf((r - centre(z)) / 0.006)); };
  // Particles at the cell centres only, so that omega per cell is the profile itself.
  const CylindricalGrid grid = CylindricalGrid::fromConfig(config);
  Snapshot s;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const double r = grid.centreR(grid.radialIndex(c)), z = grid.centreZ(grid.verticalIndex(c));
    const Vec3 x = test::cylindricalPoint(r, 0.3, z);
    test::addParticle(s, x, omega(r, z) * Vec3(-x.y(), x.x(), 0.0));
  }
  TimeAverage avg(config);
  avg.add(s);
  const Fields f = avg.evaluate();
  ASSERT_EQ(f.shearBands.size(), grid.verticalCount());
  for (const ShearBandFit& fit : f.shearBands) {
    EXPECT_EQ(fit.status, ShearBandStatus::converged);
    EXPECT_EQ(fit.points, grid.radialCount());
    EXPECT_NEAR(fit.centre, centre(fit.z), 1e-6) << "z = " << fit.z;
    EXPECT_NEAR(fit.width, 0.006, 1e-6);
  }
}

}  // namespace
}  // namespace wetgran::dem::cg
