// The shear-phase output schedule (dem/app/outputSchedule): instants rounded to whole
// steps one by one (so a window ending with the shear keeps its last sample), and
// nextAfter() visits exactly the steps at which something is due.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem/app/outputSchedule.hpp"

using namespace wetgran::dem;

namespace {
RunConfig quickLike() {
  RunConfig c;
  c.protocol.shearDuration = 0.3;
  c.output.snapshotStart = 0.2;
  c.output.snapshotInterval = 0.05;
  c.output.vtkInterval = 0.1;
  c.averaging.online = true;
  c.averaging.start = 0.1;
  c.averaging.end = 0.3;
  c.averaging.interval = 0.04;
  return c;
}
}  // namespace

TEST(OutputSchedule, LastInstantOfAWindowThatEndsWithTheShearIsKept) {
  const double dt = 1.22744e-5;  // the paper's t_c / 50: 0.05 s is 4073.5 steps
  RunConfig c = quickLike();
  c.averaging.online = false;
  const app::OutputSchedule s(c, dt);
  std::vector<std::int64_t> snapshots;
  for (std::int64_t k = 0; k <= s.finalStep(); ++k) {
    if (s.at(k).snapshot) snapshots.push_back(k);
  }
  ASSERT_EQ(snapshots.size(), 3u);  // 0.20, 0.25, 0.30 s
  EXPECT_EQ(snapshots.back(), s.finalStep());
  EXPECT_EQ(snapshots[0], std::llround(0.2 / dt));
  EXPECT_EQ(snapshots[1], std::llround(0.25 / dt));
}

TEST(OutputSchedule, NextAfterVisitsExactlyTheDueSteps) {
  const double dt = 1.1e-5;
  const app::OutputSchedule s(quickLike(), dt);
  std::vector<std::int64_t> scanned, visited;
  for (std::int64_t k = 1; k <= s.finalStep(); ++k) {
    if (s.at(k).any()) scanned.push_back(k);
  }
  for (std::int64_t k = 0; k < s.finalStep();) {
    k = s.nextAfter(k);
    if (s.at(k).any()) visited.push_back(k);
  }
  EXPECT_EQ(visited, scanned);
  EXPECT_TRUE(s.at(0).vtk);             // the settled packing
  EXPECT_TRUE(s.at(s.finalStep()).vtk);  // and the end of the shear
  // Averaging samples (0.1 + n 0.04 s up to 0.3 s: six of them) are snapshots too.
  std::size_t samplesBefore02 = 0;
  for (std::int64_t k : scanned) {
    if (k < std::llround(0.2 / dt) && s.at(k).snapshot) ++samplesBefore02;
  }
  EXPECT_EQ(samplesBefore02, 3u);  // 0.10, 0.14, 0.18 s
}

TEST(OutputSchedule, SnapshotsOffWritesOnlyAveragingSamples) {
  RunConfig c = quickLike();
  c.output.writeSnapshots = false;
  c.averaging.online = false;
  const app::OutputSchedule s(c, 1e-5);
  for (std::int64_t k = 0; k <= s.finalStep(); ++k) ASSERT_FALSE(s.at(k).snapshot) << k;
}
