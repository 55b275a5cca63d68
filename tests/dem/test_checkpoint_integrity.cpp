// Damaged checkpoints and snapshots are refused on load (issue 17, item 2): a flipped
// byte fails the dataset's checksum, and values no run can produce (NaN, a position
// outside the cell, a pair id that names no particle, an id twice) fail the physical
// check; every message names the file, the dataset and what is wrong.
#include <gtest/gtest.h>

#include "tests/dem/test_io_folder.hpp"

#include <cmath>
#include <cstring>
#include <functional>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>

#include "dem/io/checkpointFile.hpp"
#include "dem/io/snapshotFile.hpp"

namespace fs = std::filesystem;
using namespace wetgran::dem;
using wetgran::dem::testing::freshFolder;

namespace {

// A state a run could have: particles inside the default cell (r_i = 14.7 mm,
// r_o = 110 mm, fill height 40 mm, full ring), unique ids, pairs between them.
RheometerState physicalState(std::size_t n) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RheometerState s;
  Particles& p = s.particles;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = 0.02 + 0.08 * u(rng), phi = 2.0 * M_PI * u(rng), z = 0.002 + 0.03 * u(rng);
    p.id.push_back(3 * k + 2);
    p.mobility.push_back(Mobility::free);
    p.radius.push_back(1e-3);
    p.mass.push_back(8e-6);
    p.inertia.push_back(3e-12);
    p.position.push_back(Vec3(r * std::cos(phi), r * std::sin(phi), z));
    p.velocity.push_back(Vec3(u(rng), u(rng), u(rng)) * 1e-3);
    p.angularVelocity.push_back(Vec3::Zero());
    p.force.push_back(Vec3(0.0, 0.0, -8e-5));
    p.torque.push_back(Vec3::Zero());
  }
  s.neighbourReference = p.position;
  for (std::size_t k = 0; k + 1 < n; k += 2) {
    s.histories.push_back(PairHistory{p.id[k], p.id[k + 1], Vec3(1e-6, 0, 0), Vec3::Zero(),
                                      Vec3::Zero(), true});
  }
  s.phase = Phase::shear;
  s.step = 1000;
  s.time = 0.5;
  s.phaseStartTime = 0.25;
  return s;
}

RunConfig defaultConfig() {
  RunConfig config;
  config.name = "integrity";
  config.sourceText = "name = \"integrity\"\n";
  return config;
}

std::string refusal(const std::function<void()>& load) {
  try {
    load();
  } catch (const std::exception& error) {
    return error.what();
  }
  return "(accepted)";
}

// Flips one byte of the stored value `value` (found by its bytes) in the file.
void flipByteOf(const std::string& path, double value) {
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  char pattern[sizeof(double)];
  std::memcpy(pattern, &value, sizeof(double));
  const std::size_t at = bytes.find(std::string(pattern, sizeof(double)));
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(bytes.find(std::string(pattern, sizeof(double)), at + 1), std::string::npos);
  file.seekp(static_cast<std::streamoff>(at + 3));
  file.put(static_cast<char>(bytes[at + 3] ^ 0x10));
}

void expectRefused(const std::string& message, const std::string& path,
                   const std::vector<std::string>& parts) {
  EXPECT_NE(message.find(path), std::string::npos) << message;
  for (const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
}

}  // namespace

TEST(CheckpointIntegrity, APhysicalStateLoads) {
  const fs::path folder = freshFolder("integrity_good");
  const std::string path = (folder / "checkpoint.h5").string();
  io::writeCheckpoint(path, physicalState(40), defaultConfig());
  EXPECT_EQ(io::readCheckpoint(path).state.particles.size(), 40u);
  fs::remove_all(folder);
}

TEST(CheckpointIntegrity, AFlippedByteFailsTheChecksum) {
  const fs::path folder = freshFolder("integrity_flip");
  const std::string path = (folder / "checkpoint.h5").string();
  const RheometerState state = physicalState(40);
  io::writeCheckpoint(path, state, defaultConfig());
  flipByteOf(path, state.particles.velocity[17].y());
  expectRefused(refusal([&] { io::readCheckpoint(path); }), path,
                {"'/particles/velocity'", "checksum", "damaged"});
  fs::remove_all(folder);
}

TEST(CheckpointIntegrity, NaNPositionIsRefused) {
  const fs::path folder = freshFolder("integrity_nan");
  const std::string path = (folder / "checkpoint.h5").string();
  RheometerState state = physicalState(40);
  state.particles.position[9].x() = std::numeric_limits<double>::quiet_NaN();
  io::writeCheckpoint(path, state, defaultConfig());
  expectRefused(refusal([&] { io::readCheckpoint(path); }), path,
                {"'/particles/position'", "row 9", "id 29", "not finite"});
  fs::remove_all(folder);
}

TEST(CheckpointIntegrity, PositionOutsideTheCellIsRefused) {
  const fs::path folder = freshFolder("integrity_outside");
  const std::string path = (folder / "checkpoint.h5").string();
  for (const Vec3& outside : {Vec3(0.5, 0.0, 0.01), Vec3(0.05, 0.0, -0.2), Vec3(0.05, 0.0, 1e30),
                              Vec3(0.005, 0.0, 0.01)}) {
    RheometerState state = physicalState(40);
    state.particles.position[4] = outside;
    io::writeCheckpoint(path, state, defaultConfig());
    expectRefused(refusal([&] { io::readCheckpoint(path); }), path,
                  {"'/particles/position'", "row 4", "id 14", "outside the cell"});
  }
  fs::remove_all(folder);
}

TEST(CheckpointIntegrity, PairIdOfNoParticleIsRefused) {
  const fs::path folder = freshFolder("integrity_pair");
  const std::string path = (folder / "checkpoint.h5").string();
  RheometerState state = physicalState(40);
  state.histories[3].idHigh = 1000001;  // no particle has it
  io::writeCheckpoint(path, state, defaultConfig());
  expectRefused(refusal([&] { io::readCheckpoint(path); }), path,
                {"'/histories/idHigh'", "row 3", "1000001", "no particle"});
  fs::remove_all(folder);
}

TEST(CheckpointIntegrity, DuplicateParticleIdIsRefused) {
  const fs::path folder = freshFolder("integrity_duplicate");
  const std::string path = (folder / "checkpoint.h5").string();
  RheometerState state = physicalState(40);
  state.particles.id[30] = state.particles.id[12];
  io::writeCheckpoint(path, state, defaultConfig());
  expectRefused(refusal([&] { io::readCheckpoint(path); }), path,
                {"'/particles/id'", "twice", "rows 12 and 30"});
  fs::remove_all(folder);
}

TEST(SnapshotIntegrity, NaNAndFlippedBytesAreRefused) {
  const fs::path folder = freshFolder("integrity_snapshot");
  const std::string path = (folder / "snapshot.h5").string();
  Snapshot snapshot;
  static_cast<Particles&>(snapshot) = physicalState(40).particles;
  snapshot.time = 0.5;
  snapshot.velocity[6].z() = std::numeric_limits<double>::infinity();
  writeSnapshot(path, snapshot, defaultConfig());
  expectRefused(refusal([&] { readSnapshot(path); }), path,
                {"'/particles/velocity'", "row 6", "not finite"});

  snapshot.velocity[6].z() = 0.0;
  writeSnapshot(path, snapshot, defaultConfig());
  EXPECT_EQ(readSnapshot(path).size(), 40u);
  flipByteOf(path, snapshot.position[21].x());
  expectRefused(refusal([&] { readSnapshot(path); }), path,
                {"'/particles/position'", "checksum", "damaged"});
  fs::remove_all(folder);
}
