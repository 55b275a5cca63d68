// Eq. 15 on particles at rest with prescribed contact forces, and on known velocity
// fluctuations: the coarse-grained stress must equal the analytic sums.
#include <gtest/gtest.h>

#include "dem/coarse_graining/timeAverage.hpp"
#include "tests/coarse_graining/constructedParticles.hpp"

namespace wetgran::dem::cg {
namespace {

using test::addContact;
using test::addParticle;
using test::cylindricalPoint;

// The cell that holds (r, z) in smallConfig(): ir = 2 ([28, 32] mm), iz = 2 ([8, 12] mm).
constexpr double r0 = 0.0300, z0 = 0.0100;

Fields averageOf(const RunConfig& config, const std::vector<Snapshot>& snapshots) {
  TimeAverage avg(config);
  for (const Snapshot& s : snapshots) avg.add(s);
  return avg.evaluate();
}

TEST(ContactStress, RadialPairAtRestGivesSigmaRrAndPressure) {
  const RunConfig config = test::smallConfig();
  for (double phi : {0.0, 0.6, 1.3}) {  // the result must not depend on where on the ring
    Snapshot s;
    const auto i = addParticle(s, cylindricalPoint(r0 - 0.5e-3, phi, z0), Vec3::Zero());
    const auto j = addParticle(s, cylindricalPoint(r0 + 0.5e-3, phi, z0), Vec3::Zero());
    const double F = 2.5e-3;  // repulsive: the force on i points away from j (inwards)
    const Vec3 er(std::cos(phi), std::sin(phi), 0.0);
    addContact(s, i, j, -F * er);
    const Fields f = averageOf(config, {s});
    const std::size_t c = f.grid.index(2, 2);
    const double dv = f.grid.cellVolume(c);
    // Both halves: -f (x) l = F (0.5 mm) e_r e_r each, so sigma_rr = F * 1 mm / dV.
    const double expected = F * 1.0e-3 / dv;
    EXPECT_NEAR(f.stress[c](0, 0), expected, 1e-12 * expected) << "phi = " << phi;
    EXPECT_NEAR(f.p[c], expected / 3.0, 1e-12 * expected);
    EXPECT_NEAR(f.stress[c](1, 1), 0.0, 1e-12 * expected);
    EXPECT_NEAR(f.tau[c], 0.0, 1e-12 * expected);
    EXPECT_NEAR(f.mu[c], 0.0, 1e-12);
    for (std::size_t other = 0; other < f.grid.size(); ++other)
      if (other != c) {
        EXPECT_EQ(f.stress[other].norm(), 0.0);
      }
  }
}

TEST(ContactStress, TangentialForceGivesShearStress) {
  const RunConfig config = test::smallConfig();
  const double phi = 0.4, T = 1.0e-3, F = 4.0e-3;
  const Vec3 er(std::cos(phi), std::sin(phi), 0.0), ephi(-std::sin(phi), std::cos(phi), 0.0);
  Snapshot s;
  const auto i = addParticle(s, cylindricalPoint(r0 - 0.5e-3, phi, z0), Vec3::Zero());
  const auto j = addParticle(s, cylindricalPoint(r0 + 0.5e-3, phi, z0), Vec3::Zero());
  addContact(s, i, j, -F * er + T * ephi);
  const Fields f = averageOf(config, {s});
  const std::size_t c = f.grid.index(2, 2);
  const double dv = f.grid.cellVolume(c);
  // sigma_phir = -sum f_phi l_r = -T * 1 mm / dV; the symmetric part gives |tau| = T * 0.5 mm / dV.
  EXPECT_NEAR(f.stress[c](1, 0), -T * 1e-3 / dv, 1e-12 * F / dv);
  EXPECT_NEAR(f.stress[c](0, 1), 0.0, 1e-12 * F / dv);
  EXPECT_NEAR(f.tau[c], 0.5 * T * 1e-3 / dv, 1e-12 * F / dv);
  EXPECT_NEAR(f.p[c], F * 1e-3 / (3.0 * dv), 1e-12 * F / dv);
  EXPECT_NEAR(f.mu[c], 1.5 * T / F, 1e-12);
}

TEST(ContactStress, RandomContactsAtRestEqualAnalyticSums) {
  RunConfig config = test::smallConfig();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Snapshot s;
  // Ten particles inside cell (2, 2) and random forces between neighbours in the list.
  for (int k = 0; k < 10; ++k)
    addParticle(s, cylindricalPoint(r0 + 1.5e-3 * u(rng), 0.7 + 0.02 * u(rng), z0 + 1.5e-3 * u(rng)), Vec3::Zero());
  Mat3 expected = Mat3::Zero();
  double trace = 0.0;
  for (std::uint32_t k = 0; k + 1 < 10; ++k) {
    const Vec3 force(u(rng), u(rng), u(rng));
    addContact(s, k, k + 1, 1e-3 * force, 0.3e-3 * force);
    const ContactRecord& c = s.contacts.back();
    // Analytic: -f (x) l of both halves in the basis at each particle's centre.
    for (const auto& [x, fh, l] : {std::tuple{s.position[k], c.force, c.branchI},
                                   std::tuple{s.position[k + 1], Vec3(-c.force), c.branchJ}}) {
      const double phi = std::atan2(x.y(), x.x());
      const Vec3 er(std::cos(phi), std::sin(phi), 0), ep(-std::sin(phi), std::cos(phi), 0), ez(0, 0, 1);
      const Vec3 fl(fh.dot(er), fh.dot(ep), fh.dot(ez)), ll(l.dot(er), l.dot(ep), l.dot(ez));
      expected -= fl * ll.transpose();
      trace -= fh.dot(l);
    }
  }
  const Fields f = averageOf(config, {s});
  const std::size_t c = f.grid.index(2, 2);
  const double dv = f.grid.cellVolume(c);
  EXPECT_LT((f.stress[c] - expected / dv).norm(), 1e-12 * expected.norm() / dv);
  EXPECT_NEAR(f.p[c], trace / (3.0 * dv), 1e-12 * std::abs(trace) / dv);
  EXPECT_LT((f.capillaryStress[c] - 0.3 * expected / dv).norm(), 1e-12 * expected.norm() / dv);
}

TEST(ContactStress, TimeAverageIsTheMeanOverSamples) {
  RunConfig config = test::smallConfig();
  std::vector<Snapshot> samples;
  for (int k = 0; k < 3; ++k) {
    Snapshot s;
    s.shearTime = 0.1 * k;
    const auto i = addParticle(s, Vec3(r0 - 0.5e-3, 0, z0), Vec3::Zero());
    const auto j = addParticle(s, Vec3(r0 + 0.5e-3, 0, z0), Vec3::Zero());
    addContact(s, i, j, Vec3(-(k + 1) * 1e-3, 0, 0));  // 1, 2, 3 mN: mean 2 mN
    samples.push_back(s);
  }
  const Fields f = averageOf(config, samples);
  EXPECT_EQ(f.samples, 3u);
  const std::size_t c = f.grid.index(2, 2);
  EXPECT_NEAR(f.stress[c](0, 0), 2e-3 * 1e-3 / f.grid.cellVolume(c), 1e-9);
  EXPECT_NEAR(f.count[c], 2.0, 1e-15);
}

TEST(ContactStress, KineticStressIsTheVelocityFluctuation) {
  const RunConfig config = test::smallConfig();
  const double m = 2e-6, v = 0.01, drift = 0.003;
  Snapshot s;
  // Two particles on the x axis (e_phi = e_y), moving at drift +- v in phi.
  addParticle(s, Vec3(r0, 0, z0), Vec3(0, drift + v, 0), 0.5e-3, m);
  addParticle(s, Vec3(r0 + 1e-3, 0, z0), Vec3(0, drift - v, 0), 0.5e-3, m);
  const Fields f = averageOf(config, {s});
  const std::size_t c = f.grid.index(2, 2);
  const double dv = f.grid.cellVolume(c);
  EXPECT_NEAR(f.velocity[c].y(), drift, 1e-15);
  EXPECT_NEAR(f.kineticStress[c](1, 1), 2.0 * m * v * v / dv, 1e-12 * m * v * v / dv);
  EXPECT_NEAR(f.p[c], 2.0 * m * v * v / (3.0 * dv), 1e-12 * m * v * v / dv);
}

TEST(ContactStress, WallParticlesAddStressButNoMass) {
  const RunConfig config = test::smallConfig();
  Snapshot s;
  const auto i = addParticle(s, Vec3(r0 - 0.5e-3, 0, z0), Vec3::Zero());
  const auto w = addParticle(s, Vec3(r0 + 0.5e-3, 0, z0), Vec3(0, 0.5, 0), 0.5e-3, 1e-6, Mobility::rotatingWall);
  const auto w2 = addParticle(s, Vec3(r0 + 1.5e-3, 0, z0), Vec3(0, 0.5, 0), 0.5e-3, 1e-6, Mobility::rotatingWall);
  addContact(s, i, w, Vec3(-1e-3, 0, 0));
  addContact(s, w, w2, Vec3(-5e-3, 0, 0));  // wall-wall: not part of the material
  const Fields f = averageOf(config, {s});
  const std::size_t c = f.grid.index(2, 2);
  EXPECT_NEAR(f.count[c], 1.0, 1e-15);
  EXPECT_NEAR(f.velocity[c].norm(), 0.0, 1e-15);  // the wall's velocity is not averaged in
  EXPECT_NEAR(f.stress[c](0, 0), 1e-3 * 1e-3 / f.grid.cellVolume(c), 1e-9);
}

TEST(ContactStress, HalvesOfWallParticlesOnTheWallGoToTheCellNextToIt) {
  // The engine glues wall particles with their centres on r_o (and r_i, z = 0): exactly on
  // the grid's edge or, by round-off, just outside. Their halves must still count.
  for (AveragingKernel kernel : {AveragingKernel::centreInVolume, AveragingKernel::gauss}) {
    RunConfig config = test::smallConfig();
    config.averaging.kernel = kernel;
    config.averaging.kernelWidth = 1e-3;
    const double ro = config.cell.outerRadius, phi = 0.7, F = 2e-3;
    const Vec3 er(std::cos(phi), std::sin(phi), 0.0);
    Snapshot s;
    const auto i = addParticle(s, cylindricalPoint(ro - 2e-3, phi, z0), Vec3::Zero());
    const auto w = addParticle(s, cylindricalPoint(ro, phi, z0), Vec3::Zero(), 0.5e-3, 1e-6, Mobility::rotatingWall);
    const auto w2 = addParticle(s, cylindricalPoint(ro + 1e-6, phi + 0.1, z0), Vec3::Zero(), 0.5e-3, 1e-6,
                                Mobility::rotatingWall);
    const auto i2 = addParticle(s, cylindricalPoint(ro - 2e-3, phi + 0.1, z0), Vec3::Zero());
    addContact(s, i, w, -F * er);  // the wall pushes the particle inwards
    const Vec3 er2(std::cos(phi + 0.1), std::sin(phi + 0.1), 0.0);
    addContact(s, i2, w2, -F * er2);
    TimeAverage avg(config);
    avg.add(s);
    const Fields f = avg.evaluate();
    double integral = 0.0;
    for (std::size_t c = 0; c < f.grid.size(); ++c) integral += f.stress[c](0, 0) * f.volume[c];
    // Each contact: F times the distance between the centres (2 mm and 2.001 mm).
    const double expected = F * 2e-3 + F * 2.001e-3;
    EXPECT_NEAR(integral, expected, 1e-12 * expected) << kernelName(kernel);
  }
}

}  // namespace
}  // namespace wetgran::dem::cg
