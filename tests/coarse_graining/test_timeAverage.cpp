// TimeAverage: the sampling window and interval, on-line and off-line giving the same
// numbers, and clear errors for bad configuration and bad snapshots.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "dem/coarse_graining/blockAverage.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "dem/io/snapshotFile.hpp"
#include "tests/coarse_graining/constructedParticles.hpp"

namespace wetgran::dem::cg {
namespace {

Snapshot sampleAt(double t) {
  Snapshot s = test::randomRotatingParticles(test::smallConfig(), 500, 0.02, [&](double r, double) { return 0.05 + r * t; }, 9);
  s.time = 1.0 + t;
  s.shearTime = t;
  for (std::uint32_t k = 0; k + 1 < 500; k += 5) {
    test::addContact(s, k, k + 1, Vec3(1e-3, 2e-3, -1e-3), Vec3(0, 1e-4, 0));
    s.contacts.back().overlap = k % 3 == 0 ? -1e-5 : 1e-5;  // bridges across a gap and touching pairs
    s.contacts.back().bridge = k % 2 == 0;
  }
  return s;
}

// The bridge events since the snapshot at simulated time `since`: a few at particles' places.
BridgeEventLog eventsSince(const Snapshot& s, double since) {
  BridgeEventLog log{true, since, {}};
  for (std::size_t k = 0; k < 40; ++k)
    log.events.push_back(BridgeEvent{s.time, s.position[7 * k], k % 3 ? BridgeEventKind::ruptured : BridgeEventKind::formed});
  return log;
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(TimeAverage, SamplesOnlyTheWindowEveryInterval) {
  RunConfig config = test::smallConfig();
  config.averaging.start = 1.0;
  config.averaging.end = 2.0;
  config.averaging.interval = 0.25;
  TimeAverage avg(config);
  // Offered every 0.05 s (with the engine's time-step jitter) from 0 to 3 s.
  std::vector<double> taken;
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.05 * k + 1e-6 * ((k % 3) - 1);
    const bool expected = avg.wouldSample(t);
    const std::size_t before = avg.sampleCount();
    Snapshot s;
    s.shearTime = t;
    s.time = 0.5 + t;  // the shear began at simulated time 0.5 s
    avg.add(s);
    EXPECT_EQ(avg.sampleCount() - before, expected ? 1u : 0u);
    if (expected) taken.push_back(t);
  }
  ASSERT_EQ(taken.size(), 5u);  // 1, 1.25, 1.5, 1.75, 2
  for (std::size_t k = 0; k < taken.size(); ++k) EXPECT_NEAR(taken[k], 1.0 + 0.25 * k, 1e-5);
  const Fields f = avg.evaluate();
  // Simulated times, with the shear start recorded (fields format version 2).
  EXPECT_NEAR(f.timeStart, 1.5, 1e-5);
  EXPECT_NEAR(f.timeEnd, 2.5, 1e-5);
  EXPECT_NEAR(f.shearStartTime, 0.5, 1e-12);
}

TEST(TimeAverage, OfflineFromSnapshotFilesEqualsOnline) {
  const RunConfig config = test::smallConfig();
  const auto dir = std::filesystem::temp_directory_path() / "wetgran-cg-offline";
  std::filesystem::create_directories(dir);
  TimeAverage online(config), offline(config);
  double previous = 0.0;
  for (int k = 0; k <= 10; ++k) {
    Snapshot s = sampleAt(0.1 * k);
    s.bridgeEvents = eventsSince(s, previous);
    previous = s.time;
    online.add(s);
    const std::string path = (dir / ("snapshot_" + std::to_string(k) + ".h5")).string();
    io::writeSnapshot(path, s, config);
    offline.add(io::readSnapshot(path));
  }
  const Fields a = online.evaluate(), b = offline.evaluate();
  EXPECT_EQ(a.samples, 11u);
  EXPECT_EQ(b.samples, 11u);
  for (std::size_t c = 0; c < a.grid.size(); ++c) {
    EXPECT_DOUBLE_EQ(a.phi[c], b.phi[c]);
    EXPECT_DOUBLE_EQ(a.p[c], b.p[c]);
    EXPECT_DOUBLE_EQ(a.tau[c], b.tau[c]);
    EXPECT_EQ(a.gammadot[c] == b.gammadot[c] || (std::isnan(a.gammadot[c]) && std::isnan(b.gammadot[c])), true);
    // Contacts and bridges per particle from the records, the events from the chain of files.
    for (auto m : {&Fields::coordinationNumber, &Fields::bridgesPerParticle, &Fields::gapBridgeFraction,
                   &Fields::bridgeFormationRate, &Fields::bridgeRuptureRate, &Fields::bridgeRupturesPerStrain})
      EXPECT_TRUE(same((a.*m)[c], (b.*m)[c])) << c;
  }
  // The time-series errors too, bit for bit: they come from the same block sums.
  ASSERT_EQ(a.errors.tau.size(), a.grid.size());
  EXPECT_EQ(a.errors.blocks, 11u);
  std::size_t finite = 0;
  for (std::size_t c = 0; c < a.grid.size(); ++c) {
    for (auto m : {&FieldErrors::tau, &FieldErrors::p, &FieldErrors::gammadot, &FieldErrors::mu,
                   &FieldErrors::omega, &FieldErrors::tauEffectiveSamples, &FieldErrors::omegaEffectiveSamples})
      EXPECT_TRUE(same((a.errors.*m)[c], (b.errors.*m)[c])) << c;
    finite += std::isfinite(a.errors.omega[c]);
  }
  EXPECT_GT(finite, 0u);
  EXPECT_EQ(a.bridgeEvents, b.bridgeEvents);
  double n = 0.0, ruptures = 0.0;
  for (std::size_t c = 0; c < a.grid.size(); ++c) {
    if (std::isfinite(a.coordinationNumber[c])) n += a.coordinationNumber[c];
    ruptures += a.bridgeRuptureRate[c];
  }
  EXPECT_GT(n, 0.0);
  EXPECT_GT(ruptures, 0.0);
  std::filesystem::remove_all(dir);
}

// 32 samples (one per base block) whose contact forces are scaled by white noise: each
// cell's error of p is the block average of its 32 one-sample pressures, to round-off
// (p is linear in the sums; the kinetic part is the same in every sample).
TEST(TimeAverage, CellErrorsAreTheBlockAverageOfTheSamples) {
  RunConfig config = test::smallConfig();
  config.averaging.end = 3.1;  // 32 instants, 0.1 s apart
  TimeAverage avg(config);
  EXPECT_EQ(avg.instantCount(), 32u);
  EXPECT_EQ(avg.blockCount(), 32u);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<Fields> single;
  for (int k = 0; k < 32; ++k) {
    Snapshot s = sampleAt(0.0);
    const double scale = 1.0 + noise(rng);
    for (ContactRecord& c : s.contacts) c.force *= scale;
    s.shearTime = 0.1 * k;
    s.time = 1.0 + s.shearTime;
    avg.add(s);
    TimeAverage one(config);
    s.shearTime = 0.0;
    one.add(s);
    single.push_back(one.evaluate());
  }
  const Fields f = avg.evaluate();
  std::size_t checked = 0;
  for (std::size_t c = 0; c < f.grid.size(); ++c) {
    std::vector<double> p;
    for (const Fields& g : single) p.push_back(g.p[c]);
    const BlockEstimate e = blockAverage(p);
    if (!std::isfinite(e.standardError) || e.standardError == 0.0) continue;
    EXPECT_NEAR(f.errors.p[c], e.standardError, 1e-9 * e.standardError) << c;
    EXPECT_GT(f.errors.tau[c], 0.0) << c;
    EXPECT_GT(f.errors.tauEffectiveSamples[c], 0.0) << c;
    ++checked;
  }
  EXPECT_GT(checked, 10u);
}

TEST(TimeAverage, MissingOrTruncatedSnapshotNamesTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "wetgran-cg-bad";
  std::filesystem::create_directories(dir);
  const std::string missing = (dir / "snapshot_missing.h5").string();
  EXPECT_NE(messageOf([&] { io::readSnapshot(missing); }).find(missing), std::string::npos);
  const std::string good = (dir / "snapshot_good.h5").string(), cut = (dir / "snapshot_cut.h5").string();
  io::writeSnapshot(good, sampleAt(0.0), test::smallConfig());
  std::filesystem::copy_file(good, cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, std::filesystem::file_size(good) / 2);
  EXPECT_NE(messageOf([&] { io::readSnapshot(cut); }).find(cut), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(TimeAverage, BadConfigurationNamesTheKey) {
  auto keyIn = [](void (*edit)(RunConfig&)) {
    RunConfig c = test::smallConfig();
    edit(c);
    return messageOf([&] { TimeAverage avg(c); });
  };
  EXPECT_NE(keyIn([](RunConfig& c) { c.averaging.radialCellSize = 0.0; }).find("averaging.radial_cell_size_mm"), std::string::npos);
  EXPECT_NE(keyIn([](RunConfig& c) { c.averaging.verticalCellSize = -1.0; }).find("averaging.vertical_cell_size_mm"), std::string::npos);
  EXPECT_NE(keyIn([](RunConfig& c) { c.averaging.end = -1.0; }).find("averaging.end_s"), std::string::npos);
  EXPECT_NE(keyIn([](RunConfig& c) { c.averaging.interval = 0.0; }).find("averaging.interval_s"), std::string::npos);
  EXPECT_NE(keyIn([](RunConfig& c) {
              c.averaging.kernel = AveragingKernel::lucy;
              c.averaging.kernelWidth = 0.0;
            }).find("averaging.kernel_width_mm"), std::string::npos);
  EXPECT_NE(keyIn([](RunConfig& c) { c.cell.outerRadius = c.cell.innerRadius; }).find("cell.outer_radius_mm"), std::string::npos);
  EXPECT_NE(keyIn([](RunConfig& c) { c.material.density = 0.0; }).find("material.density"), std::string::npos);
}

TEST(TimeAverage, BadSnapshotAndEmptyAverageAreReported) {
  TimeAverage avg(test::smallConfig());
  EXPECT_NE(messageOf([&] { avg.evaluate(); }).find("averaging.start_s"), std::string::npos);
  Snapshot s = sampleAt(0.0);
  s.radius.pop_back();
  EXPECT_NE(messageOf([&] { avg.add(s); }).find("'radius'"), std::string::npos);
  Snapshot t = sampleAt(0.0);
  t.contacts.back().j = 100000;
  EXPECT_NE(messageOf([&] { avg.add(t); }).find("100000"), std::string::npos);
  EXPECT_EQ(avg.sampleCount(), 0u);
}

TEST(TimeAverage, FlagsCellsWithoutDroppingThem) {
  RunConfig config = test::smallConfig();
  config.averaging.minParticles = 5.0;
  config.averaging.minStrainRate = 1e-3;
  config.averaging.wallExclusion = 3e-3;
  TimeAverage avg(config);
  // Only the lower half holds particles; rigid rotation: every populated cell is quasi-static.
  avg.add(test::randomRotatingParticles(config, 3000, 0.008, [](double, double) { return 0.1; }, 4));
  const Fields f = avg.evaluate();
  ASSERT_EQ(f.phi.size(), f.grid.size());
  for (std::size_t c = 0; c < f.grid.size(); ++c) {
    const bool empty = f.z[c] > 0.008;
    EXPECT_EQ(bool(f.flags[c] & tooFewParticles), empty) << c;
    if (!empty) {
      EXPECT_TRUE(f.flags[c] & lowStrainRate) << c;
    }
    const bool wall = f.r[c] < 0.023 || f.r[c] > 0.057 || f.z[c] < 0.003;
    EXPECT_EQ(bool(f.flags[c] & wallLayer), wall) << c;
    EXPECT_EQ(bool(f.flags[c] & notFinite), empty) << c;  // no particles: no velocity
  }
}

}  // namespace
}  // namespace wetgran::dem::cg
