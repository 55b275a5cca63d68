#pragma once
// The engine's per-pair history in canonical form, as checkpoints store it
// (dem/neighbour/contactHistory.hpp converts it to and from the list's arrays).
#include <cstdint>

#include "dem/core/vector.hpp"

namespace wetgran::dem {

// History of one pair, keyed by the particles' stable ids (idLow < idHigh), so that
// it survives neighbour-list rebuilds and re-sorting.
struct PairHistory {
  std::uint64_t idLow = 0;
  std::uint64_t idHigh = 0;
  Vec3 tangentialSpring = Vec3::Zero();  // chi (Eq. 9), oriented from idLow's view
  Vec3 rollingSpring = Vec3::Zero();
  Vec3 torsionSpring = Vec3::Zero();
  bool bridgeIntact = false;  // capillary bridge formed and not yet ruptured (Eq. 12)
};

}  // namespace wetgran::dem
