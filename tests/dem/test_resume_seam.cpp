// Resume across the periodic seam (issue 17, item 1): a 30 degree sector, stopped
// while shearing with live contacts across the seam, resumed and run on for more than
// 2 500 steps, ends bit for bit in the state of the uninterrupted run and writes the
// same fields.h5. The springs of a seam pair listed with the higher id first used to
// be rotated into the other particle's frame for the checkpoint and back on load,
// which changes their last bits and, a few thousand steps later, the trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "common/hdf5File.hpp"
#include "dem/app/runDriver.hpp"
#include "dem/config/configReader.hpp"
#include "dem/io/checkpointFile.hpp"
#include "tests/dem/test_io_folder.hpp"

namespace fs = std::filesystem;
using namespace wetgran::dem;
using wetgran::common::Hdf5File;
using wetgran::dem::testing::freshFolder;

namespace {

constexpr double kPi = 3.14159265358979323846;

// About 900 free particles in a 30 degree sector, dry with friction; shear long enough
// that more than 2 500 steps follow the stop.
std::string seamRun() {
  return R"(name = "seam resume test"
threads = 1
[cell]
split_radius_mm = 30
outer_radius_mm = 40
fill_height_mm = 14
sector_angle_deg = 30
rotation_frequency_hz = 0.5
[protocol]
max_settle_time_s = 0.03
shear_duration_s = 0.06
[output]
snapshot_start_s = 0.02
snapshot_interval_s = 0.01
vtk_interval_s = 1
progress_interval_steps = 100000
[averaging]
online = true
start_s = 0.02
end_s = 0.06
interval_s = 0.01
)";
}

// Pairs with a live tangential spring whose particles lie on opposite sides of the
// seam (angular distance above half the sector): they interact through the image.
std::size_t liveSeamContacts(const RheometerState& s, double sector) {
  std::unordered_map<std::uint64_t, double> angle;
  for (std::size_t k = 0; k < s.particles.size(); ++k)
    angle[s.particles.id[k]] = std::atan2(s.particles.position[k].y(), s.particles.position[k].x());
  std::size_t n = 0;
  for (const PairHistory& h : s.histories) {
    const auto a = angle.find(h.idLow), b = angle.find(h.idHigh);
    if (a == angle.end() || b == angle.end() || h.tangentialSpring.isZero(0.0)) continue;
    if (std::abs(a->second - b->second) > 0.5 * sector) ++n;
  }
  return n;
}

std::size_t differingParticles(const Particles& a, const Particles& b) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    n += a.id[k] != b.id[k] || a.position[k] != b.position[k] || a.velocity[k] != b.velocity[k] ||
         a.angularVelocity[k] != b.angularVelocity[k];
  }
  return n;
}

std::size_t differingHistories(const std::vector<PairHistory>& a, const std::vector<PairHistory>& b) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    n += a[k].idLow != b[k].idLow || a[k].idHigh != b[k].idHigh ||
         a[k].tangentialSpring != b[k].tangentialSpring || a[k].bridgeIntact != b[k].bridgeIntact;
  }
  return n;
}

void expectSameFields(const fs::path& a, const fs::path& b) {
  const Hdf5File x(a.string(), Hdf5File::Mode::read), y(b.string(), Hdf5File::Mode::read);
  const std::pair<const char*, std::size_t> datasets[] = {
      {"/cells/count", 1}, {"/cells/u", 3},       {"/cells/omega", 1}, {"/cells/gammadot", 1},
      {"/cells/phi", 1},   {"/cells/p", 1},       {"/cells/tau", 1},   {"/cells/mu", 1},
      {"/cells/I", 1},     {"/cells/sigma", 9},   {"/cells/sigmaKinetic", 9},
      {"/shearBand/Rc", 1}, {"/shearBand/W", 1},
      // The time-series errors: block sums rebuilt from the snapshots on resume.
      {"/cells/tauError", 1}, {"/cells/pError", 1}, {"/cells/omegaError", 1}, {"/cells/muError", 1},
      {"/cells/tauEffectiveSamples", 1}, {"/shearBand/RcError", 1}};
  for (const auto& [name, columns] : datasets) {
    const auto u = columns == 1 ? x.readDoubles(name) : x.readDoubles(name, columns);
    const auto v = columns == 1 ? y.readDoubles(name) : y.readDoubles(name, columns);
    ASSERT_EQ(u.size(), v.size()) << name;
    std::size_t differing = 0;
    for (std::size_t k = 0; k < u.size(); ++k) differing += !(u[k] == v[k] || (u[k] != u[k] && v[k] != v[k]));
    EXPECT_EQ(differing, 0u) << "fields.h5 " << name << ": values that are not bit-identical";
  }
}

}  // namespace

TEST(ResumeSeam, StoppedWithLiveSeamContactsContinuesBitForBit) {
  const fs::path root = freshFolder("resume_seam");
  const RunConfig config = configFromText(seamRun(), "seam_resume_test.toml");
  std::ostringstream log;
  app::DriverOptions quiet;
  quiet.out = &log;
  ASSERT_EQ(app::startRun(config, (root / "whole").string(), quiet), app::RunOutcome::finished);
  const io::Checkpoint whole = io::readCheckpoint((root / "whole" / "checkpoint.h5").string());

  // Stop in the shear phase, at least 2 500 steps before the end.
  const std::int64_t stop = whole.state.step - 2600;
  app::DriverOptions stopEarly = quiet;
  stopEarly.stopAfterSteps = stop;
  ASSERT_EQ(app::startRun(config, (root / "pieces").string(), stopEarly), app::RunOutcome::stopped);
  const io::Checkpoint atStop = io::readCheckpoint((root / "pieces" / "checkpoint.h5").string());
  ASSERT_EQ(atStop.state.phase, Phase::shear);
  ASSERT_GE(whole.state.step - atStop.state.step, 2500);
  const std::size_t seam = liveSeamContacts(atStop.state, 30.0 * kPi / 180.0);
  ASSERT_GE(seam, 10u) << "the test needs live contacts across the seam at the stop";

  ASSERT_EQ(app::resumeRun((root / "pieces").string(), quiet), app::RunOutcome::finished);
  const io::Checkpoint pieces = io::readCheckpoint((root / "pieces" / "checkpoint.h5").string());
  ASSERT_EQ(whole.state.step, pieces.state.step);
  ASSERT_EQ(whole.state.particles.size(), pieces.state.particles.size());
  EXPECT_EQ(differingParticles(whole.state.particles, pieces.state.particles), 0u)
      << "particles not bit-identical " << whole.state.step - atStop.state.step
      << " steps after a resume with " << seam << " live seam contacts";
  ASSERT_EQ(whole.state.histories.size(), pieces.state.histories.size());
  EXPECT_EQ(differingHistories(whole.state.histories, pieces.state.histories), 0u);
  expectSameFields(root / "whole" / "fields.h5", root / "pieces" / "fields.h5");

  // Stopped in the fill: the checkpoint carries the fill's duration (/state fillDuration),
  // so the resume does not draw the fill again to learn it, and ends the same.
  app::DriverOptions stopInFill = quiet;
  stopInFill.stopAfterSteps = 50;
  ASSERT_EQ(app::startRun(config, (root / "fill").string(), stopInFill), app::RunOutcome::stopped);
  const io::Checkpoint inFill = io::readCheckpoint((root / "fill" / "checkpoint.h5").string());
  ASSERT_EQ(inFill.state.phase, Phase::fill);
  EXPECT_GT(inFill.state.fillDuration, 0.0);
  {
    const Hdf5File file((root / "fill" / "checkpoint.h5").string(), Hdf5File::Mode::read);
    EXPECT_TRUE(file.hasAttribute("/state", "fillDuration"));
  }
  ASSERT_EQ(app::resumeRun((root / "fill").string(), quiet), app::RunOutcome::finished);
  const io::Checkpoint fromFill = io::readCheckpoint((root / "fill" / "checkpoint.h5").string());
  EXPECT_EQ(differingParticles(whole.state.particles, fromFill.state.particles), 0u);
  fs::remove_all(root);
}
