// Contacts and liquid bridges per particle, and the bridge events per unit volume, time
// and strain (issue 10, item 8), against hand counts of constructed configurations.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/coarse_graining/timeAverage.hpp"
#include "tests/coarse_graining/constructedParticles.hpp"

namespace wetgran::dem::cg {
namespace {

using test::addParticle;
using test::cylindricalPoint;

constexpr double radius = 0.5e-3;

// A record between i and j with the given overlap; a bridge or not.
void addPair(Snapshot& s, std::uint32_t i, std::uint32_t j, double overlap, bool bridge) {
  test::addContact(s, i, j, Vec3(1e-3, 0.0, 0.0));
  s.contacts.back().overlap = overlap;
  s.contacts.back().bridge = bridge;
}

// Cell (ir = 2, iz = 1) of the small grid, r in [28, 32] mm, z in [4, 8] mm: particle A
// at its centre, six neighbours touching it (0.95 mm away, inside the cell), two more
// bridged to it across a gap, and a wall particle touching it. By hand, over the nine
// free particles of the cell: touching contacts 7 (A) + 6 (neighbours) = 13, bridges
// 9 (A) + 6 + 2 = 17, gap bridges 2 (A) + 2 = 4.
Snapshot constructedCell(double shearTime) {
  Snapshot s;
  s.shearTime = shearTime;
  s.time = 10.0 + shearTime;
  const double r0 = 0.030, z0 = 0.006, phi0 = 0.5, d = 0.95e-3;
  const std::uint32_t a = addParticle(s, cylindricalPoint(r0, phi0, z0), Vec3::Zero(), radius);
  const double dphi = d / r0;
  for (const Vec3& x : {cylindricalPoint(r0 + d, phi0, z0), cylindricalPoint(r0 - d, phi0, z0),
                        cylindricalPoint(r0, phi0, z0 + d), cylindricalPoint(r0, phi0, z0 - d),
                        cylindricalPoint(r0, phi0 + dphi, z0), cylindricalPoint(r0, phi0 - dphi, z0)}) {
    addPair(s, a, addParticle(s, x, Vec3::Zero(), radius), 0.05e-3, true);
  }
  for (const double dz : {1.1e-3, -1.1e-3}) {
    const Vec3 x = cylindricalPoint(r0 + 1.1e-3, phi0, z0 + dz);
    addPair(s, addParticle(s, x, Vec3::Zero(), radius), a, -0.1e-3, true);
  }
  const Vec3 w = cylindricalPoint(r0 - 0.7e-3, phi0, z0 + 0.7e-3);
  addPair(s, addParticle(s, w, Vec3::Zero(), radius, 1e-6, Mobility::staticWall), a, 0.01e-3, true);
  return s;
}

std::size_t cellOfA(const TimeAverage& avg) { return avg.grid().index(2, 1); }

TEST(ContactFields, ConstructedCellGivesTheHandCount) {
  RunConfig config = test::smallConfig();
  config.averaging.end = 0.0;  // one sample
  TimeAverage avg(config);
  avg.add(constructedCell(0.0));
  const Fields f = avg.evaluate();
  const std::size_t c = cellOfA(avg);
  EXPECT_EQ(f.count[c], 9.0);
  EXPECT_DOUBLE_EQ(f.coordinationNumber[c], 13.0 / 9.0);
  EXPECT_DOUBLE_EQ(f.bridgesPerParticle[c], 17.0 / 9.0);
  EXPECT_DOUBLE_EQ(f.gapBridgeFraction[c], 4.0 / 17.0);
  // Empty cells: nothing to count per particle.
  EXPECT_TRUE(std::isnan(f.coordinationNumber[avg.grid().index(0, 0)]));
  EXPECT_TRUE(std::isnan(f.gapBridgeFraction[avg.grid().index(0, 0)]));
  // One sample spans no time: no event densities, and the file says why.
  EXPECT_TRUE(std::isnan(f.bridgeRuptureRate[c]));
  EXPECT_NE(f.bridgeEvents.find("not counted"), std::string::npos);
}

TEST(ContactFields, DryContactsAreNoBridges) {
  RunConfig config = test::smallConfig();
  config.averaging.end = 0.0;
  TimeAverage avg(config);
  Snapshot s = constructedCell(0.0);
  s.contacts.resize(6);  // A and its six touching neighbours
  for (ContactRecord& k : s.contacts) k.bridge = false;
  avg.add(s);
  const Fields f = avg.evaluate();
  const std::size_t c = cellOfA(avg);
  EXPECT_DOUBLE_EQ(f.coordinationNumber[c], 12.0 / 9.0);  // 6 (A) + 6, over the 9 free particles
  EXPECT_EQ(f.bridgesPerParticle[c], 0.0);
  EXPECT_EQ(f.gapBridgeFraction[c], 0.0);
}

TEST(ContactFields, TimeAverageIsTheRatioOfTheSums) {
  RunConfig config = test::smallConfig();
  config.averaging.end = 0.1;
  TimeAverage avg(config);
  avg.add(constructedCell(0.0));
  Snapshot apart = constructedCell(0.1);
  apart.contacts.clear();  // the same particles, no pair
  avg.add(apart);
  const Fields f = avg.evaluate();
  const std::size_t c = cellOfA(avg);
  EXPECT_DOUBLE_EQ(f.coordinationNumber[c], 13.0 / 18.0);
  EXPECT_DOUBLE_EQ(f.bridgesPerParticle[c], 17.0 / 18.0);
  EXPECT_DOUBLE_EQ(f.gapBridgeFraction[c], 4.0 / 17.0);
}

// Particles in every cell of the lower rows, sheared (omega = b z: gammadot = b r / 2),
// at shear time t, carrying `events` since `since`.
Snapshot shearedSample(const RunConfig& config, double t, double since, std::vector<BridgeEvent> events) {
  Snapshot s = test::randomRotatingParticles(config, 4000, 0.02, [](double, double z) { return 5.0 * z; }, 3);
  s.shearTime = t;
  s.time = 2.0 + t;
  s.bridgeEvents.recorded = true;
  s.bridgeEvents.since = 2.0 + since;
  s.bridgeEvents.events = std::move(events);
  return s;
}

BridgeEvent event(double t, double r, double z, BridgeEventKind kind) {
  return BridgeEvent{2.0 + t, cylindricalPoint(r, 0.3, z), kind};
}

TEST(ContactFields, EventsBetweenTheFirstAndLastSamplePerVolumeTimeAndStrain) {
  RunConfig config = test::smallConfig();
  config.averaging.start = 0.1;
  config.averaging.end = 0.3;  // samples at 0.1, 0.2, 0.3; snapshots also at 0.05, 0.25, 0.35
  const auto ruptured = BridgeEventKind::ruptured, formed = BridgeEventKind::formed;
  // Cell c1 = (ir 2, iz 1), c2 = (ir 5, iz 2).
  const double r1 = 0.030, z1 = 0.006, r2 = 0.042, z2 = 0.010;
  TimeAverage avg(config);
  avg.add(shearedSample(config, 0.05, 0.0, {event(0.02, r1, z1, ruptured)}));         // before the window
  avg.add(shearedSample(config, 0.1, 0.05, {event(0.08, r1, z1, ruptured)}));         // before the first sample
  avg.add(shearedSample(config, 0.2, 0.1, {event(0.15, r1, z1, ruptured), event(0.16, r1, z1, ruptured),
                                           event(0.2, r2, z2, formed)}));
  avg.add(shearedSample(config, 0.25, 0.2, {event(0.21, r2, z2, formed)}));           // not a sample: counts
  avg.add(shearedSample(config, 0.3, 0.25, {event(0.3, r1, z1, ruptured)}));
  avg.add(shearedSample(config, 0.35, 0.3, {event(0.31, r1, z1, ruptured)}));         // after the last sample
  ASSERT_EQ(avg.sampleCount(), 3u);
  const Fields f = avg.evaluate();
  const std::size_t c1 = avg.grid().index(2, 1), c2 = avg.grid().index(5, 2);
  const double span = f.timeEnd - f.timeStart;
  EXPECT_NEAR(span, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(f.bridgeRuptureRate[c1], 3.0 / (f.volume[c1] * span));
  EXPECT_EQ(f.bridgeFormationRate[c1], 0.0);
  EXPECT_DOUBLE_EQ(f.bridgeFormationRate[c2], 2.0 / (f.volume[c2] * span));
  EXPECT_EQ(f.bridgeRuptureRate[c2], 0.0);
  ASSERT_GT(f.gammadot[c1], 0.0);
  EXPECT_DOUBLE_EQ(f.bridgeRupturesPerStrain[c1], f.bridgeRuptureRate[c1] / f.gammadot[c1]);
  EXPECT_DOUBLE_EQ(f.bridgeFormationsPerStrain[c2], f.bridgeFormationRate[c2] / f.gammadot[c2]);
  // Every other cell saw none.
  double others = 0.0;
  for (std::size_t c = 0; c < f.grid.size(); ++c)
    if (c != c1 && c != c2) others += f.bridgeRuptureRate[c] + f.bridgeFormationRate[c];
  EXPECT_EQ(others, 0.0);
  EXPECT_NE(f.bridgeEvents.find("counted by the engine"), std::string::npos) << f.bridgeEvents;
}

TEST(ContactFields, AGapInTheChainOfSnapshotsIsSaidNotHidden) {
  RunConfig config = test::smallConfig();
  config.averaging.end = 0.2;
  TimeAverage missing(config), unrecorded(config);
  missing.add(shearedSample(config, 0.0, -0.1, {}));
  missing.add(shearedSample(config, 0.2, 0.1, {event(0.15, 0.03, 0.006, BridgeEventKind::ruptured)}));  // 0.1 lost
  const Fields f = missing.evaluate();
  EXPECT_TRUE(std::isnan(f.bridgeRuptureRate[missing.grid().index(2, 1)]));
  EXPECT_NE(f.bridgeEvents.find("missing"), std::string::npos) << f.bridgeEvents;
  EXPECT_FALSE(std::isnan(f.coordinationNumber[missing.grid().index(2, 1)]));  // the rest is there

  Snapshot old = shearedSample(config, 0.1, 0.0, {});
  old.bridgeEvents = BridgeEventLog{};  // a file from before the count
  unrecorded.add(shearedSample(config, 0.0, -0.1, {}));
  unrecorded.add(old);
  const Fields g = unrecorded.evaluate();
  EXPECT_TRUE(std::isnan(g.bridgeFormationRate[unrecorded.grid().index(2, 1)]));
  EXPECT_NE(g.bridgeEvents.find("carries no bridge events"), std::string::npos) << g.bridgeEvents;
}

}  // namespace
}  // namespace wetgran::dem::cg
