#pragma once
// The packing of the LIGGGHTS peer (bench/peer/, a copy of ../shared/peers/liggghts/):
// reads the data file that LIGGGHTS' `write_data` writes for `atom_style granular`
// and replicates it along the periodic x axis exactly as in.bench's `replicate nrep 1 1`
// does, so that wetgran and LIGGGHTS start from the same particles in the same places.
#include <cstdint>
#include <string>
#include <vector>

#include "dem/core/vector.hpp"

namespace wetgran::bench {

using dem::Vec3;

struct PeerPacking {
  Vec3 boxLow = Vec3::Zero();
  Vec3 boxHigh = Vec3::Zero();
  std::vector<std::uint64_t> id;  // LIGGGHTS atom ids (1-based)
  std::vector<double> diameter;   // [m]
  std::vector<double> density;    // [kg/m^3]
  std::vector<Vec3> position;     // inside the box
  std::vector<int> imageX;        // LIGGGHTS image flag along x (periods crossed)
  std::vector<Vec3> velocity;
  std::vector<Vec3> angularVelocity;

  std::size_t size() const { return id.size(); }
  double lengthX() const { return boxHigh.x() - boxLow.x(); }
};

// Reads `Atoms` (atom-ID type diameter density x y z [ix iy iz]) and `Velocities`
// (atom-ID vx vy vz wx wy wz). Errors name the file and the line.
PeerPacking readLiggghtsData(const std::string& path);

// Writes a data file that readLiggghtsData and LIGGGHTS' read_data both read (atomic:
// a temporary file renamed into place).
void writeLiggghtsData(const PeerPacking& packing, const std::string& path,
                       const std::string& title);

// `replicate nrep 1 1` as LAMMPS does it: copy k (0 <= k < nrep) is the unwrapped
// position (image flag included) shifted by k * Lx, wrapped into the box of length
// nrep * Lx; its ids are shifted by k * (largest id). Image flags of the result are 0.
PeerPacking replicateAlongX(const PeerPacking& packing, int nrep);

}  // namespace wetgran::bench
