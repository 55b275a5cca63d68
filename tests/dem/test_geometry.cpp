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
  addRoughWalls(cell, mat, 10e-3, 12345, p, id);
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

namespace {

// The bottom grains (z = 0) of a cell, with their images one sector either way, and
// (if asked) whether each is static.
std::vector<Vec3> bottomWithImages(const CellGeometry& cell, std::uint64_t seed,
                                   std::vector<bool>* isStatic = nullptr) {
  Particles p;
  std::uint64_t id = 0;
  addRoughWalls(cell, MaterialParameters{}, 5e-3, seed, p, id);
  const double a = sectorAngle(cell);
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.position[i].z() != 0.0) continue;
    const Vec3& x = p.position[i];
    for (double t : {0.0, a, -a}) {
      out.emplace_back(std::cos(t) * x.x() - std::sin(t) * x.y(), std::sin(t) * x.x() + std::cos(t) * x.y(), 0.0);
      if (isStatic) isStatic->push_back(p.mobility[i] == Mobility::staticWall);
    }
  }
  return out;
}

// Distance from x to the nearest of `pts` but `skip`; with `side`, only among the grains
// on the same side of the split as pts[skip].
double nearest(const std::vector<Vec3>& pts, const Vec3& x, std::size_t skip,
               const std::vector<bool>* side = nullptr) {
  double best = 1e9;
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (k != skip && (!side || (*side)[k] == (*side)[skip])) best = std::min(best, (pts[k] - x).norm());
  return best;
}

}  // namespace

// The random bottom (issue 10 item 3) is a jammed, amorphous monolayer: no two grains
// on one side of the split closer than d (across the seam too; the two rings that close
// the split are sqrt(3)/2 d apart), no place left where a free grain could reach the
// bottom plane, a covered fraction near random sequential adsorption's jamming (0.547),
// and nearest-neighbour distances spread as in no lattice.
TEST(Cell, RandomBottomIsAJammedAmorphousMonolayer) {
  CellGeometry cell;  // the quick preset's narrowed cell
  cell.splitRadius = 45e-3;
  cell.outerRadius = 60e-3;
  cell.sectorAngle = Angle::fromDegrees(30.0);
  const double d = MaterialParameters{}.diameter;
  std::vector<bool> isStatic;
  const std::vector<Vec3> pts = bottomWithImages(cell, 7, &isStatic);
  const std::size_t n = pts.size() / 3;  // the home-sector grain comes first of each triple
  ASSERT_GT(n, 100u);
  std::vector<double> nn;
  for (std::size_t k = 0; k < pts.size(); k += 3) nn.push_back(nearest(pts, pts[k], k, &isStatic));
  const double nnMin = *std::min_element(nn.begin(), nn.end());
  EXPECT_GE(nnMin, d * (1.0 - 1e-12));
  double mean = 0.0, var = 0.0;
  for (double v : nn) mean += v / nn.size();
  for (double v : nn) var += (v - mean) * (v - mean) / nn.size();
  EXPECT_GT(std::sqrt(var), 0.02 * d);  // a lattice has none (the hexagonal bottom: 0)
  const double area = 0.5 * sectorAngle(cell) *
                      (cell.outerRadius * cell.outerRadius - cell.innerRadius * cell.innerRadius);
  const double covered = n * M_PI * 0.25 * d * d / area;
  EXPECT_GT(covered, 0.50);
  EXPECT_LT(covered, 0.60);
  // Jammed: every point of the bottom lies within ~d of a grain, so no free grain of
  // diameter d reaches z = 0 (sampled on a fine polar grid of the sector).
  double widestHole = 0.0;
  for (double r = cell.innerRadius; r <= cell.outerRadius; r += 0.2e-3)
    for (double t = 0.0; t < sectorAngle(cell); t += 0.2e-3 / r)
      widestHole = std::max(widestHole, nearest(pts, Vec3(r * std::cos(t), r * std::sin(t), 0.0), pts.size()));
  EXPECT_LT(widestHole, 1.015 * d);
  // The same seed, the same bottom; another seed, another one.
  EXPECT_EQ(bottomWithImages(cell, 7), pts);
  EXPECT_NE(bottomWithImages(cell, 8), pts);
}

// The hexagonal bottom is still there for older results: rings sqrt(3)/2 d apart from
// r_i + sqrt(3)/4 d on, none of the random grains between them.
TEST(Cell, HexagonalBottomIsRingsOfTouchingGrains) {
  CellGeometry cell;
  cell.splitRadius = 45e-3;
  cell.outerRadius = 60e-3;
  cell.sectorAngle = Angle::fromDegrees(30.0);
  cell.bottom = RoughBottom::hexagonalRings;
  const double d = MaterialParameters{}.diameter, row = 0.5 * std::sqrt(3.0) * d;
  const std::vector<Vec3> pts = bottomWithImages(cell, 7);
  for (std::size_t k = 0; k < pts.size(); k += 3) {
    const double ring = (pts[k].head<2>().norm() - cell.innerRadius - 0.5 * row) / row;
    EXPECT_NEAR(ring, std::round(ring), 1e-9);
  }
  EXPECT_EQ(bottomWithImages(cell, 8), pts);  // no random numbers
}
