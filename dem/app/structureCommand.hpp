#pragma once
// `wetgran-dem structure RUN`: how crystalline the packing of a run is (issue 10 item 3),
// from its raw snapshots (RUN/snapshots/*.h5): the bond-orientational order q_6 and the
// fraction of solid-like particles (dem/coarse_graining/bondOrder.hpp), averaged over the
// snapshots, per (r, z) cell of the run's averaging grid (centre-in-volume) into
// RUN/structure.csv, and summed over the whole packing and over its bottom layers
// (z < 4 d, where a crystal templated by the bottom would sit) on the terminal.
#include <iosfwd>
#include <string>

namespace wetgran::dem::app {

struct StructureSummary {
  std::size_t snapshots = 0;
  double q6 = 0.0, solidLike = 0.0;              // all free particles
  double bottomQ6 = 0.0, bottomSolidLike = 0.0;  // free particles with z < 4 d
};

// Throws std::runtime_error for the user (no snapshots, a snapshot of another run).
StructureSummary structureOfRun(const std::string& runFolder, const std::string& outPath,
                                std::ostream& out);

}  // namespace wetgran::dem::app
