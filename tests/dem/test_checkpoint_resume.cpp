// Checkpoint and resume give an identical trajectory: a small split-bottom run
// interrupted twice (once while settling, once while shearing) and resumed ends in
// exactly the state, bit for bit, of the same run done in one go, and writes the same
// snapshots and on-line averaged fields. A run killed with SIGKILL while it writes
// checkpoints as fast as it can always leaves a readable checkpoint, and resuming from
// it still ends identically.
#include <gtest/gtest.h>

#include "tests/dem/test_io_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "dem/app/runDriver.hpp"
#include "dem/app/snapshotList.hpp"
#include "dem/coarse_graining/fieldsFile.hpp"
#include "dem/config/configReader.hpp"
#include "dem/io/checkpointFile.hpp"
#include "dem/io/snapshotFile.hpp"

extern char** environ;

namespace fs = std::filesystem;
using namespace wetgran::dem;
using wetgran::dem::testing::freshFolder;

namespace {


// About 400 free particles in a 30 degree sector: fill, settle and shear in ~10 000 steps.
std::string smallRun(int threads) {
  return "name = \"resume test\"\nthreads = " + std::to_string(threads) + R"(
[material.capillary]
law = "willett_simple"
bridge_volume_nl = 4.2
contact_angle_deg = 10
[cell]
split_radius_mm = 30
outer_radius_mm = 40
fill_height_mm = 8
sector_angle_deg = 30
rotation_frequency_hz = 0.5
[protocol]
max_settle_time_s = 0.03
shear_duration_s = 0.04
[output]
snapshot_start_s = 0.01
snapshot_interval_s = 0.01
vtk_interval_s = 0.02
progress_interval_steps = 100000
[averaging]
online = true
start_s = 0.01
end_s = 0.04
interval_s = 0.01
)";
}

void expectSameState(const RheometerState& a, const RheometerState& b) {
  ASSERT_EQ(a.step, b.step);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.wallAngle, b.wallAngle);
  EXPECT_EQ(a.stepsSinceResort, b.stepsSinceResort);
  EXPECT_EQ(a.stepsSinceRebuild, b.stepsSinceRebuild);
  ASSERT_EQ(a.particles.size(), b.particles.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.particles.size(); ++k) {
    if (a.particles.id[k] != b.particles.id[k] || a.particles.position[k] != b.particles.position[k] ||
        a.particles.velocity[k] != b.particles.velocity[k] ||
        a.particles.angularVelocity[k] != b.particles.angularVelocity[k] ||
        a.particles.force[k] != b.particles.force[k]) {
      ++differing;
    }
  }
  EXPECT_EQ(differing, 0u) << "particles whose state is not bit-identical";
  ASSERT_EQ(a.histories.size(), b.histories.size());
  std::size_t differingPairs = 0;
  for (std::size_t k = 0; k < a.histories.size(); ++k) {
    const PairHistory& x = a.histories[k];
    const PairHistory& y = b.histories[k];
    if (x.idLow != y.idLow || x.idHigh != y.idHigh || x.tangentialSpring != y.tangentialSpring ||
        x.bridgeIntact != y.bridgeIntact) {
      ++differingPairs;
    }
  }
  EXPECT_EQ(differingPairs, 0u) << "pair histories that are not bit-identical";
}

void expectSameSnapshots(const fs::path& a, const fs::path& b) {
  const auto listA = app::listSnapshots(a / "snapshots");
  const auto listB = app::listSnapshots(b / "snapshots");
  ASSERT_EQ(listA.size(), listB.size());
  ASSERT_GT(listA.size(), 2u);
  std::size_t events = 0;
  for (std::size_t k = 0; k < listA.size(); ++k) {
    EXPECT_EQ(listA[k].step, listB[k].step);
    const Snapshot x = readSnapshot(listA[k].path.string());
    const Snapshot y = readSnapshot(listB[k].path.string());
    EXPECT_EQ(x.position, y.position) << listB[k].path;
    EXPECT_EQ(x.velocity, y.velocity) << listB[k].path;
    ASSERT_EQ(x.contacts.size(), y.contacts.size());
    for (std::size_t c = 0; c < x.contacts.size(); ++c) {
      EXPECT_EQ(x.contacts[c].force, y.contacts[c].force);
      EXPECT_EQ(x.contacts[c].bridge, y.contacts[c].bridge);
    }
    // The liquid-bridge events since the previous file: none lost or doubled by a resume.
    EXPECT_TRUE(y.bridgeEvents.recorded) << listB[k].path;
    EXPECT_EQ(x.bridgeEvents.since, y.bridgeEvents.since) << listB[k].path;
    ASSERT_EQ(x.bridgeEvents.events.size(), y.bridgeEvents.events.size()) << listB[k].path;
    for (std::size_t e = 0; e < x.bridgeEvents.events.size(); ++e) {
      EXPECT_EQ(x.bridgeEvents.events[e].time, y.bridgeEvents.events[e].time);
      EXPECT_EQ(x.bridgeEvents.events[e].centre, y.bridgeEvents.events[e].centre);
      EXPECT_EQ(x.bridgeEvents.events[e].kind, y.bridgeEvents.events[e].kind);
    }
    events += y.bridgeEvents.events.size();
  }
  EXPECT_GT(events, 0u) << "the test run should break and form bridges";
}

// The step at which `phase` ended, from the line "<phase> ended at step N" of run.log.
std::int64_t phaseEndStep(const fs::path& run, const std::string& phase) {
  std::ifstream log(run / "run.log");
  const std::string key = phase + " ended at step ";
  for (std::string line; std::getline(log, line);) {
    if (line.rfind(key, 0) == 0) return std::stoll(line.substr(key.size()));
  }
  ADD_FAILURE() << "no '" << key << "' in " << (run / "run.log");
  return 0;
}

void resumeGivesTheSameTrajectory(int threads) {
  const fs::path root = freshFolder("threads" + std::to_string(threads));
  const RunConfig config = configFromText(smallRun(threads), "resume_test.toml");
  std::ostringstream log;
  app::DriverOptions quiet;
  quiet.out = &log;

  ASSERT_EQ(app::startRun(config, (root / "whole").string(), quiet), app::RunOutcome::finished);

  // Where the phases ended in the uninterrupted run (its run.log), to stop mid-settle
  // and mid-shear at steps that are no multiple of anything.
  const std::int64_t settleEnd = phaseEndStep(root / "whole", "settle");
  const std::int64_t shearEnd = phaseEndStep(root / "whole", "shear");
  const std::int64_t firstStop = (phaseEndStep(root / "whole", "fill") + settleEnd) / 2 + 7;
  app::DriverOptions stopWhileSettling = quiet;
  stopWhileSettling.stopAfterSteps = firstStop;
  ASSERT_EQ(app::startRun(config, (root / "pieces").string(), stopWhileSettling), app::RunOutcome::stopped);
  EXPECT_EQ(io::readCheckpoint((root / "pieces" / "checkpoint.h5").string()).state.phase, Phase::settle);
  app::DriverOptions stopWhileShearing = quiet;
  stopWhileShearing.stopAfterSteps = (settleEnd + shearEnd) / 2 + 3 - firstStop;
  ASSERT_EQ(app::resumeRun((root / "pieces").string(), stopWhileShearing), app::RunOutcome::stopped);
  const io::Checkpoint midShear = io::readCheckpoint((root / "pieces" / "checkpoint.h5").string());
  EXPECT_EQ(midShear.state.phase, Phase::shear);
  EXPECT_TRUE(midShear.state.bridgeEvents.recorded) << "stopped between two snapshots: events pending";
  ASSERT_EQ(app::resumeRun((root / "pieces").string(), quiet), app::RunOutcome::finished);

  const io::Checkpoint whole = io::readCheckpoint((root / "whole" / "checkpoint.h5").string());
  const io::Checkpoint pieces = io::readCheckpoint((root / "pieces" / "checkpoint.h5").string());
  EXPECT_EQ(whole.state.phase, Phase::done);
  EXPECT_EQ(whole.configText, pieces.configText);
  expectSameState(whole.state, pieces.state);
  expectSameSnapshots(root / "whole", root / "pieces");
  // The on-line average survives the interruptions (resume re-reads the snapshots).
  std::ifstream wholeCells(root / "whole" / "cells.csv"), piecesCells(root / "pieces" / "cells.csv");
  std::stringstream a, b;
  a << wholeCells.rdbuf();
  b << piecesCells.rdbuf();
  EXPECT_FALSE(a.str().empty());
  EXPECT_EQ(a.str(), b.str());
  // ... and so do the bridge-event densities, which no snapshot before the stop holds whole.
  const cg::Fields wholeFields = cg::readFields((root / "whole" / "fields.h5").string());
  const cg::Fields piecesFields = cg::readFields((root / "pieces" / "fields.h5").string());
  EXPECT_EQ(wholeFields.bridgeEvents, piecesFields.bridgeEvents);
  EXPECT_NE(piecesFields.bridgeEvents.find("counted by the engine"), std::string::npos) << piecesFields.bridgeEvents;
  double ruptured = 0.0;
  for (std::size_t c = 0; c < wholeFields.grid.size(); ++c) {
    EXPECT_EQ(wholeFields.bridgeRuptureRate[c], piecesFields.bridgeRuptureRate[c]) << c;
    EXPECT_EQ(wholeFields.bridgeFormationRate[c], piecesFields.bridgeFormationRate[c]) << c;
    ruptured += piecesFields.bridgeRuptureRate[c];
  }
  EXPECT_GT(ruptured, 0.0);
  fs::remove_all(root);
}

}  // namespace

TEST(CheckpointResume, InterruptedTwiceEqualsUninterruptedOneThread) { resumeGivesTheSameTrajectory(1); }

TEST(CheckpointResume, InterruptedTwiceEqualsUninterruptedTwoThreads) { resumeGivesTheSameTrajectory(2); }

TEST(CheckpointResume, ResumeRefusesAFolderWithoutCheckpoint) {
  const fs::path root = freshFolder("empty");
  try {
    app::resumeRun(root.string(), app::DriverOptions{});
    FAIL() << "resumed from nothing";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("no checkpoint.h5"), std::string::npos) << error.what();
  }
  fs::remove_all(root);
}

TEST(CheckpointResume, StartRefusesAFolderThatHoldsARun) {
  const fs::path root = freshFolder("occupied");
  const RunConfig config = configFromText(smallRun(1), "resume_test.toml");
  std::ostringstream log;
  app::DriverOptions options;
  options.out = &log;
  options.stopAfterSteps = 10;
  app::startRun(config, root.string(), options);
  EXPECT_THROW(app::startRun(config, root.string(), options), std::runtime_error);
  options.overwrite = true;
  EXPECT_EQ(app::startRun(config, root.string(), options), app::RunOutcome::stopped);
  fs::remove_all(root);
}

#ifdef WETGRAN_DEM_EXE
namespace {
// Starts `wetgran-dem run CONFIG --out RUN` with its output going to `logFile`.
pid_t spawnRun(const std::string& config, const std::string& run, const std::string& logFile) {
  std::vector<std::string> args = {WETGRAN_DEM_EXE, "run", config, "--out", run};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t child = 0;
  const int status = posix_spawn(&child, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return status == 0 ? child : -1;
}

void waitFor(const fs::path& file) {
  for (int k = 0; k < 2000 && !fs::exists(file); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}
}  // namespace

TEST(CheckpointResume, KillDashNineNeverLeavesACorruptCheckpoint) {
  const fs::path root = freshFolder("kill9");
  // Checkpoint after every chunk of steps, so that the kill lands inside a write often.
  std::string text = smallRun(1);
  text.replace(text.find("progress_interval_steps = 100000"), 32,
               "progress_interval_steps = 200\ncheckpoint_interval_wall_s = 1e-9");
  std::ofstream((root / "kill9.toml").string()) << text;
  const std::string run = (root / "run").string();
  const pid_t child = spawnRun((root / "kill9.toml").string(), run, (root / "out.txt").string());
  ASSERT_GT(child, 0);
  // Wait until a few checkpoints have been written, then kill without warning.
  const fs::path checkpoint = fs::path(run) / "checkpoint.h5";
  waitFor(checkpoint);
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";

  const io::Checkpoint survivor = io::readCheckpoint(checkpoint.string());  // must not throw
  EXPECT_GT(survivor.state.step, 0);
  std::ostringstream log;
  app::DriverOptions quiet;
  quiet.out = &log;
  ASSERT_EQ(app::resumeRun(run, quiet), app::RunOutcome::finished);
  // The same run done in one go, in-process.
  ASSERT_EQ(app::startRun(configFromText(text, "kill9.toml"), (root / "whole").string(), quiet),
            app::RunOutcome::finished);
  expectSameState(io::readCheckpoint((root / "whole" / "checkpoint.h5").string()).state,
                  io::readCheckpoint(checkpoint.string()).state);
  fs::remove_all(root);
}

TEST(CheckpointResume, CtrlCWritesACheckpointAndSaysHowToResume) {
  const fs::path root = freshFolder("sigint");
  std::ofstream((root / "sigint.toml").string()) << smallRun(1);
  const std::string run = (root / "run").string();
  const std::string out = (root / "out.txt").string();
  const pid_t child = spawnRun((root / "sigint.toml").string(), run, out);
  ASSERT_GT(child, 0);
  waitFor(fs::path(run) / "config.toml");  // written just before the loop starts
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(child, SIGINT);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping cleanly";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Continue with: wetgran-dem resume " + run), std::string::npos) << text;
  const io::Checkpoint checkpoint = io::readCheckpoint((fs::path(run) / "checkpoint.h5").string());
  EXPECT_GT(checkpoint.state.step, 0);
  EXPECT_NE(checkpoint.state.phase, Phase::done);
  fs::remove_all(root);
}
#endif
