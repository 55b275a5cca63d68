// Atomic writes (common/atomicWrite, as dem/io uses them) and the ParaView particle series
// (dem/io/particleSeries): an interrupted write never damages the previous file, a
// left-over temporary file is ignored, and omega = u_phi / r is what ParaView shows.
#include <gtest/gtest.h>

#include "tests/dem/test_io_folder.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/atomicWrite.hpp"
#include "dem/io/particleSeries.hpp"
#include "dem/io/snapshotFile.hpp"

namespace fs = std::filesystem;
using namespace wetgran::dem;
using wetgran::dem::testing::freshFolder;

namespace {


std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A rigid rotation at Omega about z plus, for particle 3, a purely radial velocity.
Snapshot rotatingRing(double omega) {
  Snapshot s;
  s.time = 3.25;
  s.shearTime = 1.25;
  s.wallAngularVelocity = omega;
  const double radii[] = {0.02, 0.05, 0.08, 0.1};
  for (int k = 0; k < 4; ++k) {
    const double phi = 0.3 * k;
    const double r = radii[k];
    s.id.push_back(10 + k);
    s.mobility.push_back(k == 0 ? Mobility::staticWall : Mobility::free);
    s.radius.push_back(1e-3);
    s.mass.push_back(8.378e-6);
    s.position.emplace_back(r * std::cos(phi), r * std::sin(phi), 0.01 * k);
    const Vec3 tangential(-std::sin(phi), std::cos(phi), 0.0);
    const Vec3 radial(std::cos(phi), std::sin(phi), 0.0);
    s.velocity.push_back(k == 3 ? Vec3(0.5 * radial) : Vec3(omega * r * tangential));
    s.angularVelocity.emplace_back(0.0, 0.0, k);
  }
  return s;
}

// Reads a Float64 point array from a .vtu written with raw appended data.
std::vector<double> readArray(const std::string& vtu, const std::string& name) {
  const std::size_t tag = vtu.find("Name=\"" + name + "\"");
  const std::size_t at = vtu.find("offset=\"", tag) + 8;
  const std::size_t offset = std::stoull(vtu.substr(at, vtu.find('"', at) - at));
  const std::size_t base = vtu.find("<AppendedData encoding=\"raw\">");
  const std::size_t start = vtu.find('_', base) + 1 + offset;
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, vtu.data() + start, sizeof bytes);
  std::vector<double> values(bytes / sizeof(double));
  std::memcpy(values.data(), vtu.data() + start + sizeof bytes, bytes);
  return values;
}

}  // namespace

TEST(AtomicWrite, FailedWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path folder = freshFolder("atomic");
  const std::string path = (folder / "state.txt").string();
  wetgran::common::writeTextAtomically(path, "complete old content\n");
  EXPECT_THROW(wetgran::common::writeAtomically(path,
                                   [](const std::string& temporary) {
                                     std::ofstream(temporary) << "half of the new";
                                     throw std::runtime_error("interrupted");
                                   }),
               std::runtime_error);
  EXPECT_EQ(slurp(path), "complete old content\n");
  EXPECT_FALSE(fs::exists(wetgran::common::temporaryPathFor(path)));
  fs::remove_all(folder);
}

TEST(AtomicWrite, LeftOverTemporaryFromAKilledWriterIsIgnored) {
  const fs::path folder = freshFolder("leftover");
  fs::create_directories(folder / "snapshots");
  const std::string path = (folder / "snapshots" / "snapshot_000000000100.h5").string();
  Snapshot s = rotatingRing(0.0628);
  RunConfig config;
  writeSnapshot(path, s, config);
  // What kill -9 during the next write leaves: a partial temporary beside the file.
  const fs::path stale = folder / "snapshots" / ".snapshot_000000000100.h5.partial-99999";
  std::ofstream(stale) << "\x89HDF\r\n garbage";
  EXPECT_EQ(readSnapshot(path).id, s.id);
  // Temporaries are hidden and do not end in .h5, so a glob of *.h5 skips them.
  EXPECT_NE(stale.extension(), ".h5");
  EXPECT_EQ(fs::path(wetgran::common::temporaryPathFor(path)).filename().string().front(), '.');
  // The next write to the same target replaces it cleanly.
  s.time = 9.0;
  writeSnapshot(path, s, config);
  EXPECT_EQ(readSnapshot(path).time, 9.0);
  fs::remove_all(folder);
}

TEST(ParticleSeries, VtuHoldsOmegaAboutTheAxis) {
  const fs::path folder = freshFolder("vtu");
  const double omega = 2.0 * M_PI * 0.01;
  const Snapshot s = rotatingRing(omega);
  io::ParticleSeries series(folder.string());
  series.write(s, 1200);
  const std::string vtu = slurp(folder / "particles" / "particles_000000001200.vtu");
  EXPECT_NE(vtu.find("NumberOfPoints=\"4\""), std::string::npos);
  const std::vector<double> w = readArray(vtu, "omega");
  const std::vector<double> ratio = readArray(vtu, "omega_over_Omega");
  ASSERT_EQ(w.size(), 4u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(w[k], omega, 1e-14);   // rigid rotation: u_phi / r = Omega at any radius
    EXPECT_NEAR(ratio[k], 1.0, 1e-12);
  }
  EXPECT_NEAR(w[3], 0.0, 1e-14);       // radial motion has no u_phi
  const std::vector<double> position = readArray(vtu, "position");
  ASSERT_EQ(position.size(), 12u);
  EXPECT_EQ(position[3 * 2 + 2], s.position[2].z());
  const std::string pvd = slurp(folder / "particles.pvd");
  EXPECT_NE(pvd.find("timestep=\"3.25\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("particles/particles_000000001200.vtu"), std::string::npos);
  fs::remove_all(folder);
}

TEST(ParticleSeries, ResumeDropsEntriesAfterTheCheckpoint) {
  const fs::path folder = freshFolder("pvd");
  Snapshot s = rotatingRing(1.0);
  {
    io::ParticleSeries series(folder.string());
    for (std::int64_t step : {0, 100, 200, 300}) {
      s.time = 1e-3 * static_cast<double>(step);
      series.write(s, step);
    }
  }
  io::ParticleSeries resumed(folder.string());
  resumed.continueAfter(200);
  EXPECT_EQ(resumed.size(), 3u);  // 0, 100, 200 kept; 300 will be redone
  s.time = 0.3;
  resumed.write(s, 300);
  const std::string pvd = slurp(folder / "particles.pvd");
  EXPECT_EQ(pvd.find("particles_000000000300.vtu"), pvd.rfind("particles_000000000300.vtu"));
  EXPECT_NE(pvd.find("particles_000000000000.vtu"), std::string::npos);
  fs::remove_all(folder);
}
