// The bond-orientational order parameter q6 and the solid-like criterion
// (dem/coarse_graining/bondOrder.hpp) against closed forms: a face-centred cubic crystal
// has q6 = 0.5745 at every inner site and is solid-like; a random gas is not; rotating
// a crystal changes nothing; a crystal seen through the seam of a periodic sector keeps
// its order at the seam.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dem/coarse_graining/bondOrder.hpp"
#include "dem/experiments/splitBottom/splitBottomCell.hpp"

using namespace wetgran::dem;

namespace {

constexpr double kD = 2e-3;

// An n x n x n block of FCC unit cells of nearest-neighbour distance d, rotated about z
// by `angle` and shifted by `origin`.
Particles fcc(int n, double angle, const Vec3& origin) {
  Particles p;
  const double a = std::sqrt(2.0) * kD;  // cubic lattice constant
  const Vec3 basis[4] = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
  std::uint64_t id = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (const Vec3& b : basis) {
          const Vec3 x = a * (Vec3(i, j, k) + b);
          const Vec3 y(std::cos(angle) * x.x() - std::sin(angle) * x.y(),
                       std::sin(angle) * x.x() + std::cos(angle) * x.y(), x.z());
          appendParticle(p, id++, Mobility::free, 0.5 * kD, 2000.0, y + origin);
        }
  return p;
}

bool inner(const Vec3& x, const Vec3& lo, const Vec3& hi) {
  return (x - lo).minCoeff() > 1.5 * kD && (hi - x).minCoeff() > 1.5 * kD;
}

}  // namespace

TEST(BondOrder, FaceCentredCubicHasTheClosedFormQ6AndIsSolidLike) {
  for (double angle : {0.0, 0.3}) {
    const Particles p = fcc(5, angle, Vec3::Zero());
    const cg::BondOrder o = cg::bondOrder(p, {});
    const double a = std::sqrt(2.0) * kD * 5;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 x = p.position[i];
      const Vec3 local(std::cos(-angle) * x.x() - std::sin(-angle) * x.y(),
                       std::sin(-angle) * x.x() + std::cos(-angle) * x.y(), x.z());
      if (!inner(local, Vec3::Zero(), Vec3(a, a, a))) continue;
      EXPECT_EQ(o.neighbours[i], 12);
      EXPECT_NEAR(o.q6[i], 0.57452, 1e-4);  // Steinhardt et al. 1983, Table I
      EXPECT_EQ(o.connectedBonds[i], 12);
      EXPECT_TRUE(o.solidLike[i]);
      ++checked;
    }
    EXPECT_GT(checked, 50u);
  }
}

TEST(BondOrder, RandomGasIsNotSolidLike) {
  // Random non-overlapping spheres at a packing fraction of ~0.3 in a 20 d box.
  Particles p;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 20 * kD);
  std::uint64_t id = 0;
  const std::size_t want = std::size_t(0.3 * 8000 / (M_PI / 6));
  for (std::size_t tries = 0; p.size() < want && tries < 10000000; ++tries) {
    const Vec3 x(u(rng), u(rng), u(rng));
    bool free = true;
    for (std::size_t k = 0; k < p.size() && free; ++k) free = (p.position[k] - x).norm() >= kD;
    if (free) appendParticle(p, id++, Mobility::free, 0.5 * kD, 2000.0, x);
  }
  const cg::BondOrder o = cg::bondOrder(p, cg::BondOrderSettings{1.4 * kD, 0.0});
  std::size_t solid = 0, counted = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!inner(p.position[i], Vec3::Zero(), Vec3::Constant(20 * kD)) || o.neighbours[i] == 0) continue;
    solid += o.solidLike[i];
    ++counted;
  }
  ASSERT_GT(counted, 500u);
  EXPECT_LT(double(solid) / counted, 0.02);
}

// Wall particles are neighbours of none (their lattice is not order of the packing);
// in a periodic sector, particles on either side of the seam are neighbours.
TEST(BondOrder, WallsAreLeftOutAndTheSeamIsPeriodic) {
  Particles q = fcc(4, 0.0, Vec3::Zero());
  for (std::size_t i = 0; i < q.size(); i += 2) q.mobility[i] = Mobility::staticWall;
  const cg::BondOrder withWalls = cg::bondOrder(q, {});
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.mobility[i] != Mobility::free) {
      EXPECT_TRUE(std::isnan(withWalls.q6[i]));
      EXPECT_EQ(withWalls.neighbours[i], 0);
    }
  }
  // A sector: particles just above phi = 0 see those just below alpha through the seam.
  Particles s;
  std::uint64_t id = 0;
  const double rho = 0.05, alpha = M_PI / 6;
  for (double phi : {0.2 * kD / rho, alpha - 0.8 * kD / rho})
    appendParticle(s, id++, Mobility::free, 0.5 * kD, 2000.0, Vec3(rho * std::cos(phi), rho * std::sin(phi), 0.0));
  const cg::BondOrder seam = cg::bondOrder(s, cg::BondOrderSettings{0.0, alpha});
  EXPECT_EQ(seam.neighbours[0], 1);
  EXPECT_EQ(seam.neighbours[1], 1);
  EXPECT_EQ(cg::bondOrder(s, {}).neighbours[0], 0);  // without the seam they are far apart
}
