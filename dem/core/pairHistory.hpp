#pragma once
// The engine's per-pair history in canonical form, as checkpoints store it
// (dem/neighbour/contactHistory.hpp converts it to and from the list's arrays).
#include <cstddef>
#include <cstdint>

#include "dem/core/vector.hpp"

namespace wetgran::dem {

// History of one pair, keyed by the particles' stable ids (idLow < idHigh), so that
// it survives neighbour-list rebuilds and re-sorting.
//
// Canonical form (storedImage == 0): the springs are idLow's, relative to idHigh, in
// idLow's home frame. A record taken from a list entry whose first particle is idHigh
// and whose second (idLow) is seen through a periodic image keeps the springs as the
// list holds them -- idHigh's, relative to idLow, in idHigh's frame -- with that
// image's code in storedImage (1 or 2, dem/geometry/periodicBoundary.hpp): converting
// them to the canonical form rotates them, and rotating back does not give the same
// bits, so a checkpoint written and read back would not continue the same trajectory.
struct PairHistory {
  std::uint64_t idLow = 0;
  std::uint64_t idHigh = 0;
  Vec3 tangentialSpring = Vec3::Zero();  // chi (Eq. 9), oriented from idLow's view
  Vec3 rollingSpring = Vec3::Zero();     // the same from either particle's view
  Vec3 torsionSpring = Vec3::Zero();
  bool bridgeIntact = false;  // capillary bridge formed and not yet ruptured (Eq. 12)
  std::uint8_t storedImage = 0;  // 0: canonical; else the frame described above
};

// A particle's contact with planar wall w is kept in the same record, with idHigh =
// wallHistoryId(w): ids from kWallHistoryIdBase up are walls', never particles'.
constexpr std::uint64_t kWallHistoryIdBase = ~std::uint64_t(0) - 1023;
inline std::uint64_t wallHistoryId(std::size_t wall) { return kWallHistoryIdBase + wall; }
inline bool isWallHistoryId(std::uint64_t id) { return id >= kWallHistoryIdBase; }

}  // namespace wetgran::dem
