#pragma once
// Linked cells and a Verlet list with a skin (half list: each pair once).
//
// Built from the reference positions of the last rebuild. A pair (i, j) is listed when
// its surface gap is below `extraRange + skin`, where extraRange covers the longest
// liquid bridge (s_crit), so bridges are seen until they rupture. The list is rebuilt
// when some particle has moved more than skin/2 since (DemEngine). Pairs of two
// kinematic (wall) particles are not listed.
//
// Order: pairs are grouped by their first particle i (CSR, rowStart), i < j in slot
// order, which is what lets threads own particle ranges. Across a periodic seam, j is
// replaced by the image that is within range, whose code is stored per pair.
// The result depends only on the inputs (no hashing of addresses, no thread
// interleaving), so a resumed run rebuilds the same list from the same reference
// positions.
#include <cstdint>
#include <memory>
#include <vector>

#include "dem/core/particles.hpp"
#include "dem/geometry/periodicBoundary.hpp"

namespace wetgran::dem {

struct NeighbourList {
  std::vector<std::uint32_t> first;
  std::vector<std::uint32_t> second;
  std::vector<std::uint8_t> image;      // image code of `second` (periodicBoundary.hpp)
  std::vector<std::size_t> rowStart;    // pairs of particle i: [rowStart[i], rowStart[i+1])
  // Pairs of each row within listing range before the bridge filter (NeighbourSearchInput
  // ::previous): the work that sets the threads' ranges, the same whether or not the
  // filter ran, so that a filtered and an unfiltered list give the same ranges and the
  // same bits. Empty: the rows' own sizes.
  std::vector<std::uint32_t> rowWork;

  std::size_t size() const { return first.size(); }
  std::size_t rowPairs(std::size_t i) const { return rowStart[i + 1] - rowStart[i]; }
  std::size_t work(std::size_t i) const { return rowWork.empty() ? rowPairs(i) : rowWork[i]; }
};

struct NeighbourSearchInput {
  const std::vector<Vec3>* positions = nullptr;
  const std::vector<double>* radius = nullptr;
  const std::vector<Mobility>* mobility = nullptr;
  PeriodicBoundary periodic;
  double extraRange = 0.0;  // [m] added to R_i + R_j (longest bridge)
  double skin = 0.0;        // [m]
  // Optional (a wet list between re-sorts, the slots unchanged): the list being replaced
  // and its pairs' bridge states. A pair beyond touching reach (centre distance >=
  // R_i + R_j + skin) is then listed only if it has an intact bridge there: without one
  // it cannot touch, so cannot form one, before the next rebuild (no particle moves
  // more than skin/2), and it would only add exact zeros to the sums. Read during
  // searchRows only.
  const NeighbourList* previous = nullptr;
  const std::uint8_t* previousBridge = nullptr;
};

NeighbourList buildNeighbourList(const NeighbourSearchInput& in);

struct CellGrid;

// The same search in pieces, so that threads can share it: the constructor sorts the
// particles (and the images near the seams) into cells, serially; searchRows then lists
// the pairs of rows [lo, hi) (any thread, read only), and joinRows puts the pieces of
// consecutive row ranges together. The result is the same list as buildNeighbourList's
// for any split into pieces. The input's arrays must outlive the search.
class NeighbourSearch {
 public:
  explicit NeighbourSearch(const NeighbourSearchInput& in);
  ~NeighbourSearch();
  std::size_t particleCount() const;
  // Pairs of rows [lo, hi) into `rows` (its rowStart relative to the piece, hi - lo + 1 entries).
  void searchRows(std::size_t lo, std::size_t hi, NeighbourList& rows) const;

 private:
  NeighbourSearchInput in_;
  std::unique_ptr<CellGrid> grid_;
  std::vector<std::uint32_t> cellStart_;
  // The entries in cell order, what searchRows reads of each candidate side by side:
  // its position, slot, image code, radius and whether it is free, so that a cell's
  // candidates are read in sequence instead of through the slots.
  std::vector<Vec3> cellPts_;
  std::vector<std::uint32_t> cellWho_;
  std::vector<std::uint8_t> cellCode_;
  std::vector<double> cellRadius_;
  std::vector<std::uint8_t> cellFree_;
};

// Pieces of consecutive row ranges, in order, into one list.
void joinRows(const std::vector<NeighbourList>& parts, NeighbourList& list);

// A permutation that puts particles in linked-cell order (z, then y, then x cells of
// the given size; ties by current slot), for cache locality of the force loop.
std::vector<std::uint32_t> cellOrder(const std::vector<Vec3>& positions, double cellSize);

}  // namespace wetgran::dem
