// Determinism and continuation of the split-bottom protocol: the same run twice on two
// threads gives identical bits; captureState() and the restoring constructor continue
// the trajectory bit for bit (the checkpoint files themselves are tested by dem/io);
// the protocol goes fill -> settle -> shear -> done, stopping at each change.
#include <gtest/gtest.h>

#include <cstring>

#include "dem/experiments/splitBottom/splitBottomRheometer.hpp"
#include "tests/dem/smallWetCell.hpp"

using namespace wetgran::dem;

namespace {

// The small wet sector shared with test_determinism / test_bridgeEvents.
constexpr auto smallCell = &wetgran::dem::testing::smallWetCell;

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

void expectIdentical(const RheometerState& a, const RheometerState& b) {
  ASSERT_EQ(a.particles.id, b.particles.id);
  EXPECT_TRUE(sameBits(a.particles.position, b.particles.position));
  EXPECT_TRUE(sameBits(a.particles.velocity, b.particles.velocity));
  EXPECT_TRUE(sameBits(a.particles.angularVelocity, b.particles.angularVelocity));
  EXPECT_TRUE(sameBits(a.particles.force, b.particles.force));
  EXPECT_TRUE(sameBits(a.particles.torque, b.particles.torque));
  ASSERT_EQ(a.histories.size(), b.histories.size());
  for (std::size_t k = 0; k < a.histories.size(); ++k) {
    EXPECT_EQ(a.histories[k].idLow, b.histories[k].idLow);
    EXPECT_EQ(a.histories[k].idHigh, b.histories[k].idHigh);
    EXPECT_EQ(std::memcmp(a.histories[k].tangentialSpring.data(),
                          b.histories[k].tangentialSpring.data(), sizeof(Vec3)), 0);
    EXPECT_EQ(a.histories[k].bridgeIntact, b.histories[k].bridgeIntact);
  }
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.wallAngle, b.wallAngle);
}

std::int64_t runSteps(SplitBottomRheometer& sim, std::int64_t n) {
  std::int64_t done = 0;
  while (done < n && sim.phase() != Phase::done) done += sim.advance(n - done);
  return done;
}

}  // namespace

TEST(Determinism, SameRunTwiceOnTwoThreadsIsIdentical) {
  SplitBottomRheometer a(smallCell()), b(smallCell());
  runSteps(a, 1200);
  runSteps(b, 1200);
  expectIdentical(a.captureState(), b.captureState());
}

TEST(Determinism, ResumeContinuesBitForBit) {
  // Two threads, interrupted at an arbitrary step (not a list rebuild) of the fill.
  const RunConfig c = smallCell();
  SplitBottomRheometer whole(c);
  runSteps(whole, 777);
  const RheometerState early = whole.captureState();
  runSteps(whole, 1500 - 777);
  SplitBottomRheometer resumed(c, early);
  EXPECT_EQ(resumed.step(), 777);
  runSteps(resumed, 1500 - 777);
  expectIdentical(whole.captureState(), resumed.captureState());
}

TEST(Determinism, ResumeInTheShearPhaseContinuesBitForBit) {
  // One thread (cheaper), interrupted while the walls turn.
  RunConfig c = smallCell();
  c.threads = 1;
  c.protocol.fill = FillMethod::lattice;
  c.protocol.maxSettleTime = 0.003;
  SplitBottomRheometer whole(c);
  while (whole.phase() != Phase::shear) whole.advance(1000000);
  runSteps(whole, 137);
  const RheometerState shearing = whole.captureState();
  EXPECT_GT(shearing.wallAngle, 0.0);
  runSteps(whole, 300 - 137);
  SplitBottomRheometer resumed(c, shearing);
  EXPECT_EQ(resumed.phase(), Phase::shear);
  runSteps(resumed, 300 - 137);
  expectIdentical(whole.captureState(), resumed.captureState());
}

TEST(Protocol, PhasesInOrderAndStopsAtEachChange) {
  RunConfig c = smallCell();
  c.threads = 1;
  c.protocol.fill = FillMethod::lattice;
  c.protocol.maxSettleTime = 0.005;
  c.protocol.shearDuration = 0.005;
  SplitBottomRheometer sim(c);
  EXPECT_EQ(sim.phase(), Phase::fill);
  EXPECT_GT(sim.freeParticleCount(), 100u);
  EXPECT_GT(sim.particleCount(), sim.freeParticleCount());
  std::vector<Phase> seen{sim.phase()};
  for (int guard = 0; guard < 100000 && sim.phase() != Phase::done; ++guard) {
    const Phase before = sim.phase();
    const std::int64_t n = sim.advance(1000000);
    EXPECT_GT(n, 0);
    EXPECT_NE(sim.phase(), before) << "advance must stop at the phase change";
    seen.push_back(sim.phase());
  }
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[1], Phase::settle);
  EXPECT_EQ(seen[2], Phase::shear);
  EXPECT_EQ(seen[3], Phase::done);
  EXPECT_EQ(sim.advance(10), 0);
  const Snapshot snap = sim.snapshot();
  EXPECT_EQ(snap.size(), sim.particleCount());
  EXPECT_NEAR(snap.shearTime, c.protocol.shearDuration, 1e-12);
  EXPECT_FALSE(snap.contacts.empty());
  // Every free particle stays inside the cell.
  for (std::size_t i = 0; i < snap.size(); ++i) {
    if (snap.mobility[i] != Mobility::free) continue;
    const double rho = std::hypot(snap.position[i].x(), snap.position[i].y());
    EXPECT_GT(rho, c.cell.innerRadius);
    EXPECT_LT(rho, c.cell.outerRadius);
    EXPECT_GT(snap.position[i].z(), 0.0);
  }
}
