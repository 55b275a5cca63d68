// Checkpoints (dem/io/checkpointFile): the whole RheometerState and the configuration
// text survive a round trip bit for bit; a missing, truncated or foreign file is an
// error naming the file.
#include <gtest/gtest.h>

#include "tests/dem/test_io_folder.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "common/hdf5File.hpp"
#include "dem/io/checkpointFile.hpp"
#include "dem/io/snapshotFile.hpp"

namespace fs = std::filesystem;
using namespace wetgran::dem;
using wetgran::dem::testing::freshFolder;

namespace {


RheometerState randomState(std::size_t n, std::size_t pairs) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  // A state readCheckpoint accepts: inside the default cell (r_i = 14.7 mm,
  // r_o = 110 mm), pairs between particles of the file, sorted (dem/io/stateChecks).
  auto inCell = [&] {
    const double r = 0.06 + 0.04 * u(rng), phi = M_PI * u(rng), z = 0.011 + 0.01 * u(rng);
    return Vec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  RheometerState s;
  Particles& p = s.particles;
  for (std::size_t k = 0; k < n; ++k) {
    p.id.push_back(5 * k + 1);
    p.mobility.push_back(static_cast<Mobility>(k % 3));
    p.radius.push_back(1e-3 + 1e-5 * u(rng));
    p.mass.push_back(8e-6 + 1e-7 * u(rng));
    p.inertia.push_back(3e-12 + 1e-13 * u(rng));
    p.position.push_back(inCell());
    p.velocity.push_back(vec());
    p.angularVelocity.push_back(vec());
    p.force.push_back(vec());
    p.torque.push_back(vec());
    s.neighbourReference.push_back(vec());
  }
  s.stepsSinceResort = 417;
  s.stepsSinceRebuild = 83;
  for (std::size_t k = 0; k < pairs; ++k) {
    const std::size_t low = k / 3, high = low + 1 + k % 3;  // (idLow, idHigh) ascending
    s.histories.push_back(PairHistory{p.id[low % n], p.id[high % n], vec(), vec(), vec(), k % 2 == 0});
  }
  s.phase = Phase::shear;
  s.step = 123456789012;
  s.time = 1.0 / 3.0;
  s.phaseStartTime = 0.1 + 0.2;
  s.wallAngle = 0.0628318530717958;
  return s;
}

template <class T>
void expectSame(const std::vector<T>& a, const std::vector<T>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << what << "[" << k << "]";
}

}  // namespace

TEST(CheckpointFile, StateAndConfigRoundTripBitForBit) {
  const fs::path folder = freshFolder("roundtrip");
  const std::string path = (folder / "checkpoint.h5").string();
  const RheometerState written = randomState(101, 257);
  RunConfig config;
  config.name = "checkpoint test";
  config.sourceText = "name = \"checkpoint test\"\n# \xc3\xa9 unicode survives\n";
  io::writeCheckpoint(path, written, config);
  const io::Checkpoint read = io::readCheckpoint(path);
  EXPECT_EQ(read.configText, config.sourceText);
  EXPECT_FALSE(read.version.empty());
  const RheometerState& s = read.state;
  EXPECT_EQ(s.phase, written.phase);
  EXPECT_EQ(s.step, written.step);
  EXPECT_EQ(s.time, written.time);
  EXPECT_EQ(s.phaseStartTime, written.phaseStartTime);
  EXPECT_EQ(s.wallAngle, written.wallAngle);
  EXPECT_EQ(s.stepsSinceResort, written.stepsSinceResort);
  EXPECT_EQ(s.stepsSinceRebuild, written.stepsSinceRebuild);
  expectSame(s.neighbourReference, written.neighbourReference, "neighbourReference");
  const Particles& a = s.particles;
  const Particles& b = written.particles;
  expectSame(a.id, b.id, "id");
  expectSame(a.mobility, b.mobility, "mobility");
  expectSame(a.radius, b.radius, "radius");
  expectSame(a.mass, b.mass, "mass");
  expectSame(a.inertia, b.inertia, "inertia");
  expectSame(a.position, b.position, "position");
  expectSame(a.velocity, b.velocity, "velocity");
  expectSame(a.angularVelocity, b.angularVelocity, "angularVelocity");
  expectSame(a.force, b.force, "force");
  expectSame(a.torque, b.torque, "torque");
  ASSERT_EQ(s.histories.size(), written.histories.size());
  for (std::size_t k = 0; k < s.histories.size(); ++k) {
    const PairHistory& x = s.histories[k];
    const PairHistory& y = written.histories[k];
    EXPECT_EQ(x.idLow, y.idLow);
    EXPECT_EQ(x.idHigh, y.idHigh);
    EXPECT_EQ(x.tangentialSpring, y.tangentialSpring);
    EXPECT_EQ(x.rollingSpring, y.rollingSpring);
    EXPECT_EQ(x.torsionSpring, y.torsionSpring);
    EXPECT_EQ(x.bridgeIntact, y.bridgeIntact);
  }
  fs::remove_all(folder);
}

// A free particle that touches the planar backstop under the bottom has a history keyed
// by the wall's id (dem/core/pairHistory.hpp); the checkpoint keeps it and reads it
// back (issue 10 item 3: refused as "no particle's" id, it stopped every resume of a
// run in which a grain had found a hole in the bottom).
TEST(CheckpointFile, KeepsAContactWithAPlanarWall) {
  const fs::path folder = freshFolder("wallhistory");
  const std::string path = (folder / "checkpoint.h5").string();
  RheometerState written = randomState(4, 0);
  const std::uint64_t a = written.particles.id[0], b = written.particles.id[1];
  written.histories = {PairHistory{a, b, Vec3(1e-6, 0, 0), Vec3::Zero(), Vec3::Zero(), false},
                       PairHistory{a, wallHistoryId(0), Vec3(0, 2e-7, 0), Vec3::Zero(), Vec3::Zero(), false}};
  io::writeCheckpoint(path, written, RunConfig{});
  const io::Checkpoint read = io::readCheckpoint(path);
  ASSERT_EQ(read.state.histories.size(), 2u);
  EXPECT_EQ(read.state.histories[1].idHigh, wallHistoryId(0));
  EXPECT_EQ(read.state.histories[1].tangentialSpring, Vec3(0, 2e-7, 0));
  fs::remove_all(folder);
}

TEST(CheckpointFile, BadFilesAreNamed) {
  const fs::path folder = freshFolder("bad");
  const std::string good = (folder / "checkpoint.h5").string();
  io::writeCheckpoint(good, randomState(50, 20), RunConfig{});
  auto expectNamed = [](const std::string& path, const std::string& part) {
    try {
      io::readCheckpoint(path);
      FAIL() << path << " accepted";
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find(part), std::string::npos) << error.what();
    }
  };
  expectNamed((folder / "none.h5").string(), "does not exist");
  const std::string cut = (folder / "cut.h5").string();
  fs::copy_file(good, cut);
  fs::resize_file(cut, fs::file_size(good) / 2);
  expectNamed(cut, "");
  // A snapshot is an HDF5 file too, but not a checkpoint.
  const std::string snapshot = (folder / "snapshot.h5").string();
  Snapshot s;
  writeSnapshot(snapshot, s, RunConfig{});
  expectNamed(snapshot, "not a wetgran-dem checkpoint");
  fs::remove_all(folder);
}

// Checkpoints and snapshots share one list of /particles columns
// (dem/io/particleColumns): each file holds exactly its documented datasets
// (docs/file-formats.md), with the documented row counts, so an old file stays readable.
TEST(ParticleColumns, CheckpointAndSnapshotHoldTheirDocumentedDatasets) {
  const fs::path folder = freshFolder("columns");
  const RheometerState state = randomState(13, 5);
  RunConfig config;
  config.sourceText = "name = \"columns\"\n";
  const std::string checkpoint = (folder / "checkpoint.h5").string();
  io::writeCheckpoint(checkpoint, state, config);
  Snapshot snapshot;
  static_cast<Particles&>(snapshot) = state.particles;
  const std::string snapshotPath = (folder / "snapshot.h5").string();
  writeSnapshot(snapshotPath, snapshot, config);

  const std::vector<std::string> all{"id", "mobility", "radius", "mass", "inertia", "position",
                                     "velocity", "angularVelocity", "force", "torque"};
  const std::vector<std::string> inSnapshot{"id", "mobility", "radius", "mass", "position", "velocity",
                                            "angularVelocity"};
  const wetgran::common::Hdf5File c(checkpoint, wetgran::common::Hdf5File::Mode::read);
  const wetgran::common::Hdf5File s(snapshotPath, wetgran::common::Hdf5File::Mode::read);
  for (const std::string& name : all) {
    const std::string path = "/particles/" + name;
    EXPECT_TRUE(c.exists(path)) << path;
    const bool wanted = std::find(inSnapshot.begin(), inSnapshot.end(), name) != inSnapshot.end();
    EXPECT_EQ(s.exists(path), wanted) << path;
  }
  EXPECT_EQ(c.readUint8("/particles/mobility").size(), 13u);
  EXPECT_EQ(c.readVec3("/particles/torque").size(), 13u);
  EXPECT_EQ(s.readUint64("/particles/id"), state.particles.id);
  // What a snapshot does not carry stays empty when it is read back.
  const Snapshot back = readSnapshot(snapshotPath);
  EXPECT_EQ(back.position, state.particles.position);
  EXPECT_TRUE(back.inertia.empty() && back.force.empty() && back.torque.empty());
  fs::remove_all(folder);
}

// A full disk while a checkpoint is written (issue 17, item 3): the write fails with a
// message naming the checkpoint, the process exits cleanly (no SIGSEGV in HDF5's
// shutdown at exit, which a failed H5Fclose used to cause), the previous checkpoint
// still loads and no temporary is left. The full disk is a file-size limit
// (RLIMIT_FSIZE) in a forked child with SIGXFSZ ignored: writes beyond it fail with
// EFBIG, as they would with ENOSPC, and no root or special file system is needed.
TEST(CheckpointFile, FullDiskExitsCleanlyAndKeepsThePreviousCheckpoint) {
  const fs::path folder = freshFolder("fulldisk");
  const std::string path = (folder / "checkpoint.h5").string();
  const RheometerState previous = randomState(50, 20);
  io::writeCheckpoint(path, previous, RunConfig{});
  const std::string messageFile = (folder / "message.txt").string();

  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{64 * 1024, 64 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int code = 0;
    try {
      io::writeCheckpoint(path, randomState(4000, 4000), RunConfig{});
    } catch (const std::exception& error) {
      std::ofstream(messageFile) << error.what();
      code = 3;
    }
    std::exit(code);  // runs the exit handlers, where HDF5's shutdown used to crash
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_FALSE(WIFSIGNALED(status)) << "killed by signal " << WTERMSIG(status);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << "the write did not fail";
  std::ifstream in(messageFile);
  const std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find(path + ": "), std::string::npos) << message;
  EXPECT_NE(message.find("disk full?"), std::string::npos) << message;

  const io::Checkpoint survivor = io::readCheckpoint(path);
  EXPECT_EQ(survivor.state.particles.id, previous.particles.id);
  EXPECT_EQ(survivor.state.particles.position, previous.particles.position);
  for (const auto& entry : fs::directory_iterator(folder)) {
    EXPECT_EQ(entry.path().filename().string().find(".checkpoint.h5.partial"), std::string::npos)
        << "left behind: " << entry.path();
  }
  fs::remove_all(folder);
}
