#pragma once
// Where the engine keeps its particles between neighbour-list rebuilds: back in the
// home cell of the periodic boundaries, and from time to time re-sorted in linked-cell
// order so that neighbours sit close in memory.
#include <cstdint>
#include <vector>

#include "dem/core/particles.hpp"
#include "dem/geometry/periodicBoundary.hpp"

namespace wetgran::dem {

// Brings particles back into the home cell; appends the ids moved and the image codes
// used (for rotateWrappedHistories), and, if asked, the code of each slot (0 = not moved).
void wrapIntoHomeCell(Particles& p, const PeriodicBoundary& periodic, const ImageTable& images,
                      std::vector<std::uint64_t>& ids, std::vector<std::uint8_t>& codes,
                      std::vector<std::uint8_t>* slotCodes = nullptr);

// Re-orders every particle array in the order of linked cells of size `cellSize`.
void sortIntoCellOrder(Particles& p, double cellSize);

}  // namespace wetgran::dem
