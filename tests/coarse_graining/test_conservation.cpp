// The kernels conserve mass, momentum and the contact stress: field integrals equal
// the particle sums to round-off, whatever the kernel and its width.
#include <gtest/gtest.h>

#include "dem/coarse_graining/cellSums.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "tests/coarse_graining/constructedParticles.hpp"

namespace wetgran::dem::cg {
namespace {

struct Case {
  AveragingKernel kernel;
  double width;
};

TEST(Conservation, FieldIntegralsEqualParticleSums) {
  const RunConfig config = test::smallConfig();
  const CylindricalGrid grid = CylindricalGrid::fromConfig(config);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Snapshot s = test::randomRotatingParticles(config, 3000, 0.02, [](double r, double z) { return 0.3 + 5 * r + 2 * z; }, 5);
  for (Vec3& v : s.velocity) v += 0.01 * Vec3(u(rng), u(rng), u(rng));
  // Some wall particles (no mass in the fields) and particles outside the grid.
  for (std::size_t k = 0; k < 200; k += 7) s.mobility[k] = Mobility::staticWall;
  // (beyond the reach of every kernel below: a smooth kernel of a particle just outside
  // the grid does reach into it, which is right, but then the sums differ).
  test::addParticle(s, Vec3(0.002, 0.001, 0.005), Vec3(1, 2, 3));  // r < r_i
  test::addParticle(s, Vec3(0.030, 0.001, 0.040), Vec3(1, 2, 3));  // above the grid
  // Contacts between particles whose branch vectors lie inside the grid.
  auto inner = [](const Vec3& x) {
    const double r = radialCoordinate(x);
    return r > 0.025 && r < 0.055 && x.z() > 0.003 && x.z() < 0.017;
  };
  for (std::uint32_t k = 0; k < 3000; k += 3) {
    for (std::uint32_t j = k + 1; j < std::min<std::uint32_t>(k + 200, 3000); ++j) {
      const Vec3 xi = s.position[k], xj = s.position[j];
      if ((xi - xj).norm() > 0.006 || !inner(xi) || !inner(xj)) continue;
      test::addContact(s, k, j, 1e-3 * Vec3(u(rng), u(rng), u(rng)), 1e-4 * Vec3(u(rng), u(rng), u(rng)));
      break;
    }
  }
  double mass = 0.0, trace = 0.0;
  Vec3 momentum = Vec3::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.mobility[i] != Mobility::free || !grid.contains(radialCoordinate(s.position[i]), s.position[i].z())) continue;
    mass += s.mass[i];
    momentum += s.mass[i] * (cylindricalBasis(s.position[i]) * s.velocity[i]);
  }
  for (const ContactRecord& c : s.contacts) {
    if (s.mobility[c.i] != Mobility::free && s.mobility[c.j] != Mobility::free) continue;
    trace -= c.force.dot(c.branchI) + (-c.force).dot(c.branchJ);
  }
  ASSERT_GT(s.contacts.size(), 20u);

  for (const Case& k : {Case{AveragingKernel::centreInVolume, 0.0}, Case{AveragingKernel::gauss, 1.5e-3},
                        Case{AveragingKernel::gauss, 3e-3}, Case{AveragingKernel::lucy, 3e-3},
                        Case{AveragingKernel::lucy, 9e-3}}) {
    CellSums sums(grid.size());
    depositSnapshot(s, grid, Kernel(k.kernel, k.width), sums);
    double m = 0.0, t = 0.0;
    Vec3 p = Vec3::Zero();
    for (std::size_t c = 0; c < grid.size(); ++c) {
      m += sums.mass[c];
      p += sums.momentum[c];
      t += sums.contactMoment[c].trace();
    }
    const std::string name = std::string(kernelName(k.kernel)) + " " + std::to_string(k.width);
    EXPECT_NEAR(m, mass, 1e-13 * mass) << name;
    EXPECT_LT((p - momentum).norm(), 1e-12 * momentum.norm()) << name;
    // The contact stress of contacts whose branch points all lie inside the grid.
    EXPECT_NEAR(t, trace, 1e-12 * std::abs(trace)) << name;

    // The same through the public fields: sum phi dV = sum V_i.
    RunConfig c2 = config;
    c2.averaging.kernel = k.kernel;
    c2.averaging.kernelWidth = k.width > 0 ? k.width : 1e-3;
    TimeAverage avg(c2);
    avg.add(s);
    const Fields f = avg.evaluate();
    double solid = 0.0, expected = 0.0;
    for (std::size_t c = 0; c < grid.size(); ++c) solid += f.phi[c] * f.volume[c];
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.mobility[i] == Mobility::free && grid.contains(radialCoordinate(s.position[i]), s.position[i].z()))
        expected += 4.0 / 3.0 * test::pi * std::pow(s.radius[i], 3);
    EXPECT_NEAR(solid, expected, 1e-12 * expected) << name;
  }
}

}  // namespace
}  // namespace wetgran::dem::cg
