#pragma once
// ParaView particle output: one VTK XML unstructured-grid file (.vtu, binary appended
// data) per output instant, and a .pvd index that lists them with their times, so
// ParaView opens the whole series as one animated data set. Each particle is a vertex
// with id, mobility (0 free, 1 static wall, 2 rotating wall), radius, velocity,
// angular_velocity, and omega = u_phi / r, the angular velocity of its centre about the
// cell's z axis, with omega_over_Omega = omega / Omega: colour by it and the shear band
// is the zone where it goes from 0 (static inner part) to 1 (rotating outer part).
// Every file is written atomically (common/atomicWrite).
#include <cstdint>
#include <string>
#include <vector>

#include "dem/core/snapshot.hpp"

namespace wetgran::dem::io {

// Writes one .vtu file.
void writeParticleVtu(const std::string& path, const Snapshot& snapshot);

class ParticleSeries {
 public:
  // Files go to RUN/particles/particles_STEP.vtu, the index to RUN/particles.pvd.
  explicit ParticleSeries(std::string runFolder);

  // For resume: keeps the entries of an existing RUN/particles.pvd up to and
  // including `step` (later ones belong to the part of the run being redone).
  void continueAfter(std::int64_t step);

  // Writes the .vtu for `step`, then the updated .pvd index.
  void write(const Snapshot& snapshot, std::int64_t step);

  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::int64_t step;
    double time;
    std::string file;  // relative to the run folder
  };
  void writeIndex() const;

  std::string runFolder_;
  std::vector<Entry> entries_;
};

}  // namespace wetgran::dem::io
