// Eq. 16: rigid rotation has no strain rate; imposed shear fields give their known one;
// the finite differences are second order.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/coarse_graining/strainRate.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "tests/coarse_graining/constructedParticles.hpp"

namespace wetgran::dem::cg {
namespace {

TEST(StrainRate, RigidRotationGivesZeroEverywhere) {
  for (AveragingKernel kernel : {AveragingKernel::centreInVolume, AveragingKernel::gauss, AveragingKernel::lucy}) {
    RunConfig config = test::smallConfig();
    config.averaging.kernel = kernel;
    config.averaging.kernelWidth = 2e-3;
    const double omega = 0.0628;
    TimeAverage avg(config);
    avg.add(test::randomRotatingParticles(config, 4000, 0.02, [&](double, double) { return omega; }, 3));
    const Fields f = avg.evaluate();
    std::size_t checked = 0;
    for (std::size_t c = 0; c < f.grid.size(); ++c) {
      if (f.flags[c] & tooFewParticles) continue;
      ++checked;
      EXPECT_NEAR(f.omega[c], omega, 1e-14);
      EXPECT_LT(f.gammadot[c], 1e-14) << "cell " << c << " kernel " << kernelName(kernel);
      // u_phi itself is Omega times the mean radius of the cell's particles, not zero.
      EXPECT_GT(f.velocity[c].y(), 0.9 * omega * config.cell.innerRadius);
    }
    EXPECT_EQ(checked, f.grid.size());
  }
}

// Particles exactly at the cell centres, spread around the ring, moving with omega(r, z).
template <class Omega>
Fields onCellCentres(const RunConfig& config, Omega omega) {
  const CylindricalGrid grid = CylindricalGrid::fromConfig(config);
  Snapshot s;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const double r = grid.centreR(grid.radialIndex(c)), z = grid.centreZ(grid.verticalIndex(c));
    for (double phi : {0.1, 0.5, 0.9, 1.3}) {
      const Vec3 x = test::cylindricalPoint(r, phi, z);
      test::addParticle(s, x, omega(r, z) * Vec3(-x.y(), x.x(), 0.0));
    }
  }
  TimeAverage avg(config);
  avg.add(s);
  return avg.evaluate();
}

TEST(StrainRate, VerticalSimpleShearGivesHalfRTimesRate) {
  // omega = b z: u_phi = b r z, du_phi/dz = b r, du_phi/dr - u_phi/r = 0: gammadot = b r / 2.
  const double b = 3.0;  // [1/(m s)]
  const Fields f = onCellCentres(test::smallConfig(), [&](double, double z) { return b * z; });
  for (std::size_t c = 0; c < f.grid.size(); ++c)
    EXPECT_NEAR(f.gammadot[c], 0.5 * b * f.r[c], 1e-12) << "cell " << c;
}

TEST(StrainRate, RadialShearOfQuadraticOmegaIsExactEvenAtTheEdges) {
  // omega = a + c r^2: r domega/dr = 2 c r^2; second-order differences (central and
  // one-sided three-point) are exact for a quadratic, so every cell must match.
  const double a = 0.1, c2 = 40.0;
  const Fields f = onCellCentres(test::smallConfig(), [&](double r, double) { return a + c2 * r * r; });
  for (std::size_t c = 0; c < f.grid.size(); ++c)
    EXPECT_NEAR(f.gammadot[c], c2 * f.r[c] * f.r[c], 1e-12) << "cell " << c;
}

TEST(StrainRate, CombinedShearAroundAnUnusableCell) {
  const CylindricalGrid grid(0.02, 0.004, 10, 0.0, 0.004, 6, test::pi / 2);
  const double c2 = 40.0, b = 3.0;
  std::vector<double> omega(grid.size());
  std::vector<bool> usable(grid.size(), true);
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const double r = grid.centreR(grid.radialIndex(c)), z = grid.centreZ(grid.verticalIndex(c));
    omega[c] = c2 * r * r + b * z;
  }
  const std::size_t hole = grid.index(4, 3);
  usable[hole] = false;
  omega[hole] = 1e9;  // garbage that must not leak into the neighbours
  const std::vector<double> g = strainRate(grid, omega, usable);
  for (std::size_t c = 0; c < grid.size(); ++c) {
    if (c == hole) {
      EXPECT_TRUE(std::isnan(g[c]));
      continue;
    }
    const double r = grid.centreR(grid.radialIndex(c));
    EXPECT_NEAR(g[c], 0.5 * r * std::hypot(2.0 * c2 * r, b), 1e-12) << "cell " << c;
  }
}

TEST(StrainRate, CouetteProfileConvergesAtSecondOrder) {
  // omega = C / r^2 (Newtonian Couette flow): gammadot = |C| / r^2 exactly.
  const double C = 1e-4;
  double previous = 0.0;
  for (std::size_t n : {40, 80, 160}) {
    const CylindricalGrid grid(0.02, 0.04 / double(n), n, 0.0, 0.004, 3, test::pi / 2);

    std::vector<double> omega(grid.size());
    for (std::size_t c = 0; c < grid.size(); ++c) {
      const double r = grid.centreR(grid.radialIndex(c));
      omega[c] = C / (r * r);
    }
    const std::vector<double> g = strainRate(grid, omega, std::vector<bool>(grid.size(), true));
    double error = 0.0;
    for (std::size_t c = 0; c < grid.size(); ++c) {
      const double r = grid.centreR(grid.radialIndex(c));
      error = std::max(error, std::abs(g[c] - C / (r * r)) / (C / (r * r)));
    }
    if (previous > 0.0) {
      EXPECT_NEAR(previous / error, 4.0, 0.6) << "n = " << n << " error " << error;  // 2nd order
    }
    previous = error;
  }
  EXPECT_LT(previous, 1e-3);
}

}  // namespace
}  // namespace wetgran::dem::cg
