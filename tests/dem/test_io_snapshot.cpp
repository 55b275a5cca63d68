// Snapshot files (dem/io/snapshotFile): a round trip is exact, and a missing,
// truncated or foreign file is an error that names the file.
#include <gtest/gtest.h>

#include "tests/dem/test_io_folder.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <random>

#include "dem/io/snapshotFile.hpp"

namespace fs = std::filesystem;
using namespace wetgran::dem;
using wetgran::dem::testing::freshFolder;

namespace {


Snapshot randomSnapshot(std::size_t n, std::size_t m) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  // Inside the default cell (r_i = 14.7 mm, r_o = 110 mm): readSnapshot checks it.
  auto inCell = [&] {
    const double r = 0.06 + 0.04 * u(rng), phi = M_PI * u(rng), z = 0.011 + 0.01 * u(rng);
    return Vec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  Snapshot s;
  s.time = 1.2345678901234567;
  s.shearTime = 0.1 + 1e-17;
  s.wallAngularVelocity = 2.0 * 3.141592653589793 * 0.01;
  for (std::size_t k = 0; k < n; ++k) {
    s.id.push_back(1000 + 3 * k);
    s.mobility.push_back(static_cast<Mobility>(k % 3));
    s.radius.push_back(1e-3 * (1.0 + 0.1 * u(rng)));
    s.mass.push_back(8.378e-6 * (1.0 + 0.1 * u(rng)));
    s.position.push_back(inCell());
    s.velocity.push_back(vec());
    s.angularVelocity.push_back(vec());
  }
  for (std::size_t k = 0; k < m; ++k) {
    ContactRecord c;
    c.i = static_cast<std::uint32_t>(k % n);
    c.j = static_cast<std::uint32_t>((k * 7 + 1) % n);
    c.force = vec();
    c.capillaryForce = vec();
    c.branchI = vec();
    c.branchJ = vec();
    c.overlap = u(rng) * 1e-5;
    s.contacts.push_back(c);
  }
  return s;
}

RunConfig someConfig() {
  RunConfig config;
  config.name = "roundtrip";
  config.sourceText = "name = \"roundtrip\"\n[material]\ndiameter_mm = 2.0\n";
  return config;
}

}  // namespace

TEST(SnapshotFile, RoundTripIsBitExact) {
  const fs::path folder = freshFolder("roundtrip");
  const std::string path = (folder / "snapshot.h5").string();
  const Snapshot written = randomSnapshot(57, 131);
  writeSnapshot(path, written, someConfig());
  const Snapshot read = readSnapshot(path);

  EXPECT_EQ(read.time, written.time);
  EXPECT_EQ(read.shearTime, written.shearTime);
  EXPECT_EQ(read.wallAngularVelocity, written.wallAngularVelocity);
  EXPECT_EQ(read.id, written.id);
  EXPECT_EQ(read.mobility, written.mobility);
  EXPECT_EQ(read.radius, written.radius);
  EXPECT_EQ(read.mass, written.mass);
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t k = 0; k < written.size(); ++k) {
    EXPECT_EQ(read.position[k], written.position[k]);
    EXPECT_EQ(read.velocity[k], written.velocity[k]);
    EXPECT_EQ(read.angularVelocity[k], written.angularVelocity[k]);
  }
  ASSERT_EQ(read.contacts.size(), written.contacts.size());
  for (std::size_t k = 0; k < written.contacts.size(); ++k) {
    const ContactRecord& a = read.contacts[k];
    const ContactRecord& b = written.contacts[k];
    EXPECT_EQ(a.i, b.i);
    EXPECT_EQ(a.j, b.j);
    EXPECT_EQ(a.force, b.force);
    EXPECT_EQ(a.capillaryForce, b.capillaryForce);
    EXPECT_EQ(a.branchI, b.branchI);
    EXPECT_EQ(a.branchJ, b.branchJ);
    EXPECT_EQ(a.overlap, b.overlap);
  }
  // No temporary file is left beside the finished one.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++files;
  EXPECT_EQ(files, 1u);
  fs::remove_all(folder);
}

TEST(SnapshotFile, EmptyContactListRoundTrips) {
  const fs::path folder = freshFolder("empty");
  const std::string path = (folder / "s.h5").string();
  writeSnapshot(path, randomSnapshot(4, 0), someConfig());
  const Snapshot read = readSnapshot(path);
  EXPECT_EQ(read.size(), 4u);
  EXPECT_TRUE(read.contacts.empty());
  fs::remove_all(folder);
}

namespace {
void expectErrorNaming(const std::string& path, const std::string& alsoContains) {
  try {
    readSnapshot(path);
    FAIL() << "reading " << path << " should have thrown";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(alsoContains), std::string::npos) << message;
  }
}
}  // namespace

TEST(SnapshotFile, MissingFileIsNamed) {
  const fs::path folder = freshFolder("missing");
  expectErrorNaming((folder / "nowhere.h5").string(), "does not exist");
  fs::remove_all(folder);
}

TEST(SnapshotFile, TruncatedFileIsNamed) {
  const fs::path folder = freshFolder("truncated");
  const std::string path = (folder / "cut.h5").string();
  writeSnapshot(path, randomSnapshot(200, 500), someConfig());
  const auto size = fs::file_size(path);
  // Cut at several places: inside the data, inside the metadata, after the superblock.
  for (const auto keep : {size - 1, size / 2, std::uintmax_t{600}, std::uintmax_t{10}}) {
    const std::string cut = (folder / ("cut_" + std::to_string(keep) + ".h5")).string();
    fs::copy_file(path, cut);
    fs::resize_file(cut, keep);
    expectErrorNaming(cut, "");
  }
  fs::remove_all(folder);
}

TEST(SnapshotFile, ForeignFileIsRejected) {
  const fs::path folder = freshFolder("foreign");
  const std::string text = (folder / "text.h5").string();
  std::ofstream(text) << "this is not HDF5\n";
  expectErrorNaming(text, "not an HDF5 file");
  fs::remove_all(folder);
}

TEST(SnapshotFile, FailedWriteLeavesThePreviousFileIntact) {
  const fs::path folder = freshFolder("intact");
  const std::string path = (folder / "s.h5").string();
  const Snapshot first = randomSnapshot(10, 5);
  writeSnapshot(path, first, someConfig());
  Snapshot broken = randomSnapshot(10, 5);
  broken.radius.pop_back();  // inconsistent: the writer refuses it
  EXPECT_THROW(writeSnapshot(path, broken, someConfig()), std::invalid_argument);
  EXPECT_EQ(readSnapshot(path).radius, first.radius);
  fs::remove_all(folder);
}

// A contact across the seam of a 30 degree sector keeps j in its own frame; the file
// says which image of j touches i (format version 2), so that x_j - x_i can be formed.
TEST(SnapshotFile, ContactsAcrossTheSeamCarryTheImageOfJ) {
  const fs::path folder = freshFolder("snapshot_image");
  const double rMid = 0.035, a = 1e-3, deg = M_PI / 180.0;
  Snapshot s;
  const auto at = [&](double phiDeg) { return Vec3(rMid * std::cos(phiDeg * deg), rMid * std::sin(phiDeg * deg), 0.01); };
  // i just above the face phi = 0, j just below the face phi = 30 deg, k beside i.
  for (const Vec3& x : {at(1.0), at(29.0), at(4.0)}) {
    s.id.push_back(s.id.size());
    s.mobility.push_back(Mobility::free);
    s.radius.push_back(a);
    s.mass.push_back(1e-5);
    s.position.push_back(x);
    s.velocity.push_back(Vec3::Zero());
    s.angularVelocity.push_back(Vec3::Zero());
  }
  // Finite records (Eigen leaves vectors uninitialised; the reader refuses non-finite ones).
  const auto record = [](std::uint32_t i, std::uint32_t j) {
    ContactRecord c;
    c.i = i;
    c.j = j;
    c.force = c.capillaryForce = c.branchI = c.branchJ = Vec3::Zero();
    return c;
  };
  s.contacts = {record(0, 1), record(0, 2), record(1, 0)};
  RunConfig config = someConfig();
  config.cell.sectorAngle = Angle::fromDegrees(30.0);
  const std::string path = (folder / "seam.h5").string();
  writeSnapshot(path, s, config);
  const Snapshot read = readSnapshot(path);
  ASSERT_EQ(read.contactImage.size(), 3u);
  EXPECT_EQ(read.contactImage[0], -1);  // j rotated by -30 deg lies at -1 deg, beside i
  EXPECT_EQ(read.contactImage[1], 0);
  EXPECT_EQ(read.contactImage[2], 1);
  fs::remove_all(folder);
}
