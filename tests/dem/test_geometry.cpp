// The split-bottom cell builder: rough walls split at r_s into static and rotating
// parts, seam-periodic rings, the fill count, and the radius distributions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dem/geometry/particleRadius.hpp"
#include "dem/experiments/splitBottom/splitBottomCell.hpp"

using namespace wetgran::dem;

TEST(Cell, RoughWallsSplitAtSplitRadius) {
  CellGeometry cell;  // paper geometry, quarter ring
  cell.sectorAngle = Angle::fromDegrees(90.0);
  MaterialParameters mat;
  Particles p;
  std::uint64_t id = 0;
  addRoughWalls(cell, mat, 10e-3, p, id);
  ASSERT_GT(p.size(), 1000u);
  std::size_t bottomStatic = 0, bottomRotating = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    const double rho = std::hypot(x.x(), x.y()), phi = std::atan2(x.y(), x.x());
    EXPECT_GE(phi, 0.0);
    EXPECT_LT(phi, 0.5 * M_PI);
    EXPECT_EQ(p.radius[i], 0.5 * mat.diameter);
    if (x.z() == 0.0) {  // bottom
      (rho < cell.splitRadius ? bottomStatic : bottomRotating)++;
      EXPECT_EQ(p.mobility[i], rho < cell.splitRadius ? Mobility::staticWall : Mobility::rotatingWall);
    } else if (std::abs(rho - cell.innerRadius) < 1e-12) {
      EXPECT_EQ(p.mobility[i], Mobility::staticWall);
    } else {
      EXPECT_NEAR(rho, cell.outerRadius, 1e-12);
      EXPECT_EQ(p.mobility[i], Mobility::rotatingWall);
    }
  }
  // Bottom area split: (r_s^2 - r_i^2) : (r_o^2 - r_s^2) within a ring's worth.
  const double ratio = (cell.splitRadius * cell.splitRadius - cell.innerRadius * cell.innerRadius) /
                       (cell.outerRadius * cell.outerRadius - cell.splitRadius * cell.splitRadius);
  EXPECT_NEAR(double(bottomStatic) / double(bottomRotating), ratio, 0.05 * ratio);
  // Neighbours within a ring are at least one diameter apart, gaps at most ~1.15 d.
  // (Checked on the outer cylinder's first ring, across the seam too.)
  std::vector<double> phis;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mobility[i] == Mobility::rotatingWall && p.position[i].z() > 0.0 &&
        p.position[i].z() < 2e-3)
      phis.push_back(std::atan2(p.position[i].y(), p.position[i].x()));
  std::sort(phis.begin(), phis.end());
  ASSERT_GT(phis.size(), 10u);
  const double spacing = (phis[1] - phis[0]) * cell.outerRadius;
  EXPECT_GE(spacing, mat.diameter * (1 - 1e-12));
  EXPECT_LT(spacing, 1.15 * mat.diameter);
  // Seam: last to first across phi = 90 deg is the same spacing.
  EXPECT_NEAR((phis.front() + 0.5 * M_PI - phis.back()) * cell.outerRadius, spacing, 1e-9);
}

TEST(Cell, FillCountAndDeterministicFill) {
  CellGeometry cell;
  cell.innerRadius = 10e-3;
  cell.splitRadius = 20e-3;
  cell.outerRadius = 30e-3;
  cell.fillHeight = 6e-3;
  cell.sectorAngle = Angle::fromDegrees(45.0);
  MaterialParameters mat;
  ProtocolParameters prot;
  const std::size_t n = fillParticleCount(cell, mat, 0.62);
  const double volume = 0.5 * M_PI / 4 * (29e-3 * 29e-3 - 11e-3 * 11e-3) * 6e-3;
  EXPECT_NEAR(double(n), 0.62 * volume / (4.0 / 3.0 * M_PI * 1e-9), 1.0);
  for (FillMethod method : {FillMethod::lattice, FillMethod::randomInsertion}) {
    prot.fill = method;
    Particles a, b;
    std::uint64_t ia = 0, ib = 0;
    addFillParticles(cell, mat, prot, n, a, ia);
    addFillParticles(cell, mat, prot, n, b, ib);
    ASSERT_EQ(a.size(), n);
    EXPECT_EQ(a.position, b.position);
    // No two free particles overlap, all inside the annulus sector.
    for (std::size_t i = 0; i < n; ++i) {
      const double rho = std::hypot(a.position[i].x(), a.position[i].y());
      EXPECT_GT(rho, cell.innerRadius + mat.diameter);
      EXPECT_LT(rho, cell.outerRadius - mat.diameter);
      for (std::size_t j = i + 1; j < n; ++j)
        EXPECT_GE((a.position[i] - a.position[j]).norm(), a.radius[i] + a.radius[j]);
    }
  }
}

TEST(Cell, RadiusDistributions) {
  MaterialParameters mat;
  std::mt19937_64 rng(7);
  auto mono = drawRadii(mat, 100, rng);
  for (double r : mono) EXPECT_EQ(r, 1e-3);
  mat.polydispersity = 0.2;
  for (RadiusDistribution d : {RadiusDistribution::uniform, RadiusDistribution::logNormal}) {
    mat.distribution = d;
    const auto r = drawRadii(mat, 200000, rng);
    double mean = 0.0, cube = 0.0, lo = 1.0, hi = 0.0;
    for (double x : r) {
      mean += x;
      cube += x * x * x;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    mean /= double(r.size());
    cube /= double(r.size());
    EXPECT_NEAR(mean, 1e-3, 2e-6) << int(d);
    EXPECT_NEAR(cube, meanCubedRadius(mat), 0.01 * cube) << int(d);
    EXPECT_GE(lo, smallestRadius(mat));
    EXPECT_LE(hi, 2e-3);
    if (d == RadiusDistribution::uniform) {
      EXPECT_GE(lo, 0.8e-3);
      EXPECT_LE(hi, 1.2e-3);
    }
  }
}
