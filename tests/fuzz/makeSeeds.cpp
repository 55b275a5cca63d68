// Writes the seeds of the HDF5 fuzz targets into the folder given as argument:
// fields/fields.h5 (a three-cell table, laid out as the reader tests' fixture writes
// it) and checkpoint/checkpoint.h5 (four particles of the quick preset's cell, two
// pair histories, quick.toml's resolved text), each a few kB, written by the same
// code as the real files so the seeds follow the formats. docs/testing.md.
#include <cstdio>
#include <filesystem>
#include <string>

#include "dem/config/configReader.hpp"
#include "dem/io/checkpointFile.hpp"
#include "rheology/readers/cellTable.hpp"
#include "tests/rheology/hdf5Fixture.hpp"

namespace fs = std::filesystem;

namespace {

void writeFieldsSeed(const fs::path& file) {
  wetgran::rheology::CellTable t;
  t.r = {0.05, 0.06, 0.07};
  t.z = {0.010, 0.010, 0.015};
  t.phi = {0.58, 0.57, 0.55};
  t.gammadot = {0.5, 2.0, 8.0};
  t.tau = {120.0, 130.0, 150.0};
  t.p = {300.0, 310.0, 320.0};
  t.eta = {240.0, 65.0, 18.75};
  t.I = {1e-3, 4e-3, 1.6e-2};
  t.mu = {0.4, 0.42, 0.47};
  t.count = {40.0, 42.0, 38.0};
  t.flags = {0, 0, 1};
  t.runs.push_back({file, 2.2e-3, 2500.0, "fuzz-seed"});
  wetgran::rheology::fixtures::writeCellTableHdf5(file, t);
}

void writeCheckpointSeed(const fs::path& file) {
  using namespace wetgran::dem;
  const RunConfig config = loadConfig(std::string(WETGRAN_SOURCE_DIR) + "/cases/dem/quick.toml");
  RheometerState s;
  Particles& p = s.particles;
  for (std::size_t k = 0; k < 4; ++k) {
    p.id.push_back(k + 1);
    p.mobility.push_back(k == 0 ? static_cast<Mobility>(1) : static_cast<Mobility>(0));
    p.radius.push_back(1.1e-3);
    p.mass.push_back(1.4e-5);
    p.inertia.push_back(0.4 * 1.4e-5 * 1.1e-3 * 1.1e-3);
    p.position.push_back(Vec3(0.05 + 2.2e-3 * k, 1e-3, 5e-3));
    p.velocity.push_back(Vec3(0.0, 1e-3 * k, 0.0));
    p.angularVelocity.push_back(Vec3::Zero());
    p.force.push_back(Vec3(0.0, 0.0, -1.4e-4));
    p.torque.push_back(Vec3::Zero());
    s.neighbourReference.push_back(p.position.back());
  }
  s.histories.push_back(PairHistory{1, 2, Vec3(1e-7, 0, 0), Vec3::Zero(), Vec3::Zero(), true});
  s.histories.push_back(PairHistory{2, 3, Vec3(0, 2e-7, 0), Vec3::Zero(), Vec3::Zero(), false});
  s.phase = Phase::shear;
  s.step = 2500;
  s.time = 0.25;
  s.phaseStartTime = 0.2;
  s.wallAngle = 1e-3;
  s.stepsSinceResort = 12;
  io::writeCheckpoint(file.string(), s, config);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SEED_FOLDER\n", argv[0]);
    return 2;
  }
  const fs::path folder = argv[1];
  fs::create_directories(folder / "fields");
  fs::create_directories(folder / "checkpoint");
  writeFieldsSeed(folder / "fields" / "fields.h5");
  writeCheckpointSeed(folder / "checkpoint" / "checkpoint.h5");
  return 0;
}
