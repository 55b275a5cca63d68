// Liquid-bridge events (issue 10, item 8): the engine notes each bridge that forms at
// contact and each that ruptures beyond s_crit (Eq. 12), once, at the step it happens and
// at the midpoint of the pair; counting changes no trajectory; the events not yet in a
// snapshot survive a checkpoint; snapshot files keep the bridge flags and the events.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "dem/engine/demEngine.hpp"
#include "dem/experiments/splitBottom/splitBottomRheometer.hpp"
#include "dem/interaction/ruptureDistance.hpp"
#include "dem/io/checkpointFile.hpp"
#include "dem/io/snapshotFile.hpp"
#include "tests/dem/smallWetCell.hpp"
#include "tests/dem/test_two_spheres.hpp"

using namespace wetgran::dem;

namespace {

constexpr double radius = 1e-3, volume = 42e-12;

// Two free spheres of huge mass (the bridge does not change their motion), touching with
// a small overlap at `centre`, along x, moving apart (or together) at `speed` each.
DemEngine pairAt(const Vec3& centre, double overlap, double speed, CapillaryLaw law) {
  const DemEngineSettings s = wetgran::dem::testing::twoSphereSettings(law, volume);
  Particles p;
  for (int k = 0; k < 2; ++k) {
    const double sign = k == 0 ? -1.0 : 1.0;
    p.id.push_back(std::uint64_t(7 + k));
    p.mobility.push_back(Mobility::free);
    p.radius.push_back(radius);
    p.mass.push_back(1e30);
    p.inertia.push_back(1e30 * radius * radius);
    p.position.push_back(centre + Vec3(sign * (radius - 0.5 * overlap), 0.0, 0.0));
    p.velocity.push_back(Vec3(sign * speed, 0.0, 0.0));
    p.angularVelocity.push_back(Vec3::Zero());
  }
  return DemEngine(s, std::move(p));
}

double gapOf(const DemEngine& e) { return wetgran::dem::testing::gap(e, radius); }

Vec3 midpointOf(const DemEngine& e) { return 0.5 * (e.particles().position[0] + e.particles().position[1]); }

class BridgeEvents : public ::testing::TestWithParam<CapillaryLaw> {};

TEST_P(BridgeEvents, APairPulledApartPastSCritRupturesOnceThere) {
  const Vec3 centre(0.031, 0.012, 0.004);
  DemEngine e = pairAt(centre, 1e-6, 0.05, GetParam());
  e.setBridgeEventRecording(true);
  ASSERT_EQ(e.bridgeCount(), 1u);  // formed when the engine set up the touching pair
  const double sCrit = ruptureDistance(radius, volume, 0.0);
  double gapBefore = gapOf(e);
  while (e.bridgeCount() == 1 && e.stepCount() < 10000) {
    gapBefore = gapOf(e);
    e.step();
  }
  const std::vector<BridgeEvent> events = e.takeBridgeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, BridgeEventKind::ruptured);
  EXPECT_EQ(events[0].time, e.time());                    // at the step that broke it
  EXPECT_GT(gapOf(e), sCrit * (1.0 - 1e-9));             // Eq. 12: beyond s_crit ...
  EXPECT_LE(gapBefore, sCrit * (1.0 + 1e-9));            // ... and not the step before
  EXPECT_LT((events[0].centre - midpointOf(e)).norm(), 1e-15);  // the same positions
  EXPECT_LT((events[0].centre - centre).norm(), 1e-12);  // the pair moves symmetrically (round-off)
  e.run(200);                                             // apart: nothing more happens
  EXPECT_TRUE(e.takeBridgeEvents().empty());
}

TEST_P(BridgeEvents, APairBroughtIntoContactFormsOneBridge) {
  const Vec3 centre(-0.02, 0.045, 0.011);
  DemEngine e = pairAt(centre, -0.2e-3, -0.05, GetParam());  // 0.2 mm apart, approaching
  e.setBridgeEventRecording(true);
  ASSERT_EQ(e.bridgeCount(), 0u);
  while (gapOf(e) > 0.0) e.step();
  e.run(3);  // in contact: the bridge stays, no second event
  const std::vector<BridgeEvent> events = e.takeBridgeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, BridgeEventKind::formed);
  EXPECT_NEAR((events[0].centre - centre).norm(), 0.0, 1e-12);
  EXPECT_EQ(e.bridgeCount(), 1u);
}

TEST_P(BridgeEvents, NothingIsNotedWhileRecordingIsOff) {
  DemEngine e = pairAt(Vec3(0.03, 0.0, 0.0), 1e-6, 0.05, GetParam());
  e.run(2000);
  EXPECT_EQ(e.bridgeCount(), 0u);
  EXPECT_TRUE(e.takeBridgeEvents().empty());
}

INSTANTIATE_TEST_SUITE_P(CapillaryLaws, BridgeEvents,
                         ::testing::Values(CapillaryLaw::willettSimple, CapillaryLaw::willettFull));

// The small wet sector shared with test_determinism / test_bridgeEvents.
constexpr auto smallCell = &wetgran::dem::testing::smallWetCell;

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

std::size_t intactBridges(const RheometerState& s) {
  std::size_t n = 0;
  for (const PairHistory& h : s.histories) n += h.bridgeIntact ? 1 : 0;
  return n;
}

std::size_t countOf(const std::vector<BridgeEvent>& events, BridgeEventKind kind) {
  std::size_t n = 0;
  for (const BridgeEvent& e : events) n += e.kind == kind ? 1 : 0;
  return n;
}

void expectSameEvents(const std::vector<BridgeEvent>& a, const std::vector<BridgeEvent>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].time, b[k].time) << k;
    EXPECT_EQ(a[k].centre, b[k].centre) << k;
    EXPECT_EQ(a[k].kind, b[k].kind) << k;
  }
}

TEST(BridgeEventCounting, ChangesNoTrajectoryAndAccountsForEveryBridge) {
  SplitBottomRheometer quiet(smallCell()), counting(smallCell());
  quiet.advance(600);
  counting.advance(600);
  const std::size_t before = intactBridges(counting.captureState());
  EXPECT_TRUE(counting.takeBridgeEvents().events.empty());  // the first call starts the count
  quiet.advance(900);
  counting.advance(900);
  const RheometerState a = quiet.captureState(), b = counting.captureState();
  EXPECT_TRUE(sameBits(a.particles.position, b.particles.position));
  EXPECT_TRUE(sameBits(a.particles.velocity, b.particles.velocity));
  EXPECT_TRUE(sameBits(a.particles.force, b.particles.force));
  const BridgeEventLog log = counting.takeBridgeEvents();
  ASSERT_TRUE(log.recorded);
  const std::size_t formed = countOf(log.events, BridgeEventKind::formed);
  const std::size_t ruptured = countOf(log.events, BridgeEventKind::ruptured);
  EXPECT_GT(formed, 10u);
  EXPECT_GT(ruptured, 10u);
  // Every bridge that exists now either existed before or formed since, less those that broke.
  EXPECT_EQ(intactBridges(b) + ruptured, before + formed);
}

TEST(BridgeEventCounting, EventsNotYetInASnapshotSurviveACheckpoint) {
  const RunConfig c = smallCell();
  SplitBottomRheometer whole(c);
  whole.advance(600);
  whole.takeBridgeEvents();
  whole.advance(333);
  // Checkpointed mid-interval, through the file, and continued.
  const auto path = std::filesystem::temp_directory_path() / ("wetgran-bridge-events-" + std::to_string(::getpid()) + ".h5");
  io::writeCheckpoint(path.string(), whole.captureState(), c);
  const io::Checkpoint read = io::readCheckpoint(path.string());
  std::filesystem::remove(path);
  ASSERT_TRUE(read.state.bridgeEvents.recorded);
  EXPECT_FALSE(read.state.bridgeEvents.events.empty());
  expectSameEvents(read.state.bridgeEvents.events, whole.captureState().bridgeEvents.events);
  SplitBottomRheometer resumed(c, read.state);
  whole.advance(400);
  resumed.advance(400);
  const BridgeEventLog a = whole.takeBridgeEvents(), b = resumed.takeBridgeEvents();
  EXPECT_EQ(a.since, b.since);
  expectSameEvents(a.events, b.events);  // neither lost nor doubled
}

TEST(BridgeEventCounting, SnapshotFilesKeepBridgeFlagsAndEvents) {
  const RunConfig c = smallCell();
  SplitBottomRheometer sim(c);
  sim.advance(600);
  sim.takeBridgeEvents();
  sim.advance(300);
  Snapshot s = sim.snapshot();
  s.bridgeEvents = sim.takeBridgeEvents();
  ASSERT_FALSE(s.bridgeEvents.events.empty());
  std::size_t gapBridges = 0;
  for (const ContactRecord& k : s.contacts) {
    EXPECT_TRUE(k.bridge) << "a wet run's touching pairs have bridges, and a gap pair is listed for its bridge";
    gapBridges += k.overlap <= 0.0 ? 1 : 0;
  }
  EXPECT_GT(gapBridges, 0u);
  const auto path = std::filesystem::temp_directory_path() / ("wetgran-bridge-snapshot-" + std::to_string(::getpid()) + ".h5");
  io::writeSnapshot(path.string(), s, c);
  const Snapshot t = io::readSnapshot(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(t.contacts.size(), s.contacts.size());
  for (std::size_t k = 0; k < s.contacts.size(); ++k) EXPECT_EQ(t.contacts[k].bridge, s.contacts[k].bridge);
  EXPECT_TRUE(t.bridgeEvents.recorded);
  EXPECT_EQ(t.bridgeEvents.since, s.bridgeEvents.since);
  expectSameEvents(t.bridgeEvents.events, s.bridgeEvents.events);
  // A snapshot nobody counted events for has no /bridgeEvents and reads back so.
  s.bridgeEvents = BridgeEventLog{};
  io::writeSnapshot(path.string(), s, c);
  EXPECT_FALSE(io::readSnapshot(path.string()).bridgeEvents.recorded);
  std::filesystem::remove(path);
}

}  // namespace
