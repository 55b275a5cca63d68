// Eq. 13 on known packings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dem/coarse_graining/averagingWarnings.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "tests/coarse_graining/constructedParticles.hpp"

namespace wetgran::dem::cg {
namespace {

// Simple cubic lattice of spacing a filling the quarter ring of `config` up to zTop.
Snapshot cubicLattice(const RunConfig& config, double a, double radius, double zTop) {
  Snapshot s;
  const double ri = config.cell.innerRadius, ro = config.cell.outerRadius;
  for (double z = 0.5 * a; z < zTop; z += a)
    for (double x = 0.5 * a; x < ro; x += a)
      for (double y = 0.5 * a; y < ro; y += a) {
        const double r = std::hypot(x, y);
        if (r >= ri && r < ro) test::addParticle(s, Vec3(x, y, z), Vec3::Zero(), radius);
      }
  return s;
}

TEST(SolidFraction, RingsOfParticlesGiveTheirExactVolumeFraction) {
  // n particles on the centre circle of every cell: phi = n V_p / (Theta r dr dz).
  const RunConfig config = test::smallConfig();
  const CylindricalGrid grid = CylindricalGrid::fromConfig(config);
  Snapshot s;
  const double radius = 0.8e-3;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const double r = grid.centreR(grid.radialIndex(c)), z = grid.centreZ(grid.verticalIndex(c));
    const int n = 5 + static_cast<int>(c % 7);
    for (int k = 0; k < n; ++k) test::addParticle(s, test::cylindricalPoint(r, (k + 0.5) * test::pi / 2 / n, z), Vec3::Zero(), radius);
  }
  TimeAverage avg(config);
  avg.add(s);
  const Fields f = avg.evaluate();
  const double vp = 4.0 / 3.0 * test::pi * radius * radius * radius;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const int n = 5 + static_cast<int>(c % 7);
    EXPECT_NEAR(f.phi[c], n * vp / grid.cellVolume(c), 1e-13);
    EXPECT_NEAR(f.count[c], n, 1e-13);
  }
}

TEST(SolidFraction, SimpleCubicLatticeGivesPiOverSix) {
  // Spacing = diameter: phi = pi/6 = 0.5236. The lattice does not line up with the
  // torus-shaped cells, so a cell sees a fluctuating number of sites; a smooth
  // kernel wider than the spacing averages most of that out (to ~2 %).
  RunConfig config = test::smallConfig();
  config.cell.fillHeight = 0.032;  // grid up to 40 mm, lattice up to 40 mm
  config.averaging.kernel = AveragingKernel::gauss;
  config.averaging.kernelWidth = 4e-3;
  const double a = 2e-3;
  TimeAverage avg(config);
  avg.add(cubicLattice(config, a, 0.5 * a, 0.040));
  const Fields f = avg.evaluate();
  const double expected = test::pi / 6.0;
  std::size_t checked = 0;
  for (std::size_t c = 0; c < f.grid.size(); ++c) {
    // Interior cells: the kernel does not reach the walls of the packing.
    const double r = f.r[c], z = f.z[c];
    if (r < 0.034 || r > 0.046 || z < 0.014 || z > 0.026) continue;
    EXPECT_NEAR(f.phi[c], expected, 0.02 * expected) << "r = " << r << " z = " << z;
    ++checked;
  }
  EXPECT_GE(checked, 6u);

  // Centre-in-volume over the same interior, summed: the site count per volume.
  config.averaging.kernel = AveragingKernel::centreInVolume;
  TimeAverage civ(config);
  civ.add(cubicLattice(config, a, 0.5 * a, 0.040));
  const Fields g = civ.evaluate();
  double solid = 0.0, volume = 0.0;
  for (std::size_t c = 0; c < g.grid.size(); ++c) {
    if (g.r[c] < 0.026 || g.r[c] > 0.054) continue;
    solid += g.phi[c] * g.volume[c];
    volume += g.volume[c];
  }
  EXPECT_NEAR(solid / volume, expected, 0.01 * expected);
}

TEST(SolidFraction, CentreInVolumeAboveTheDensestPackingIsSaidAndGaussSmoothsItAway) {
  // Issue 10, item 3: a simple cubic lattice of 2 mm spheres (phi = pi/6 = 0.52) on cells
  // of 3 x 2.5 mm. Whole particles counted in the cell of their centre give cells that hold
  // two planes of centres phi ~ 0.52 x 2 / 1.25 = 0.84 > 0.74: counting noise, no packing.
  RunConfig config = test::smallConfig();
  config.averaging.radialCellSize = 3e-3;
  config.averaging.verticalCellSize = 2.5e-3;
  const double a = 2e-3;
  const Snapshot lattice = cubicLattice(config, a, 0.5 * a, 0.016);
  TimeAverage civ(config);
  civ.add(lattice);
  const Fields g = civ.evaluate();
  EXPECT_GT(*std::max_element(g.phi.begin(), g.phi.end()), 0.8);
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_NE(g.warnings[0].find("phi exceeds 0.74"), std::string::npos) << g.warnings[0];
  EXPECT_NE(g.warnings[0].find("counting noise"), std::string::npos) << g.warnings[0];
  EXPECT_NE(g.warnings[0].find("kernel = \"gauss\""), std::string::npos) << g.warnings[0];

  // The Gaussian of w = d_P/2 spreads each particle over about its own size: below the bound.
  config.averaging.kernel = AveragingKernel::gauss;
  config.averaging.kernelWidth = 0.5 * a;
  TimeAverage gauss(config);
  gauss.add(lattice);
  const Fields f = gauss.evaluate();
  EXPECT_LT(*std::max_element(f.phi.begin(), f.phi.end()), densestPacking);
  EXPECT_TRUE(f.warnings.empty());
}

}  // namespace
}  // namespace wetgran::dem::cg
