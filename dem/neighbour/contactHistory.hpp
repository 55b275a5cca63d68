#pragma once
// Per-contact history (tangential spring chi, rolling and torsion springs, the
// capillary bridge's state) stored beside the neighbour list, one entry per listed
// pair, and carried across list rebuilds, re-sorting and seam crossings through a
// canonical form keyed by the particles' stable ids (PairHistory).
//
// Canonical form: the springs are those of the particle with the lower id relative to
// the other, expressed in the frame of the lower-id particle's own (home) position.
// In the list, a pair (i, j, image) stores them for i relative to j in i's frame,
// j being seen through `image`; the conversion flips the sign of the tangential and
// torsion springs (not the rolling one, whose velocity -R_eff (omega_i - omega_j) x n
// is the same from both sides) when id_i > id_j and rotates through the image when
// the lower-id particle is the imaged one.
//
// Wall contacts use the same record with idHigh = wallHistoryId(w).
#include <cstdint>
#include <vector>

#include "dem/core/pairHistory.hpp"
#include "dem/core/particles.hpp"
#include "dem/geometry/periodicBoundary.hpp"
#include "dem/neighbour/neighbourList.hpp"

namespace wetgran::dem {

// wallHistoryId, kWallHistoryIdBase: dem/core/pairHistory.hpp (checkpoints store them).

// History arrays aligned with a NeighbourList.
struct PairHistoryArrays {
  std::vector<Vec3> tangential;
  std::vector<Vec3> rolling;   // empty unless rolling resistance is on
  std::vector<Vec3> torsion;   // empty unless torsion resistance is on
  std::vector<std::uint8_t> bridge;

  void resize(std::size_t n, bool withRolling, bool withTorsion);
};

// Wall contacts: (particle slot, wall index) with the tangential spring, global frame.
struct WallContactList {
  std::vector<std::uint32_t> particle;
  std::vector<std::uint16_t> wall;
  std::vector<Vec3> tangential;
  std::size_t size() const { return particle.size(); }
};

// How harvestHistories writes the springs of a pair listed as (idHigh, idLow, image != 0):
// `canonical` rotates them into idLow's frame (needed across rebuilds, where particles
// are wrapped and the pair may be listed the other way round); `asListed` keeps them
// bit for bit with the image code (PairHistory::storedImage), for checkpoints.
enum class HistoryFrame { canonical, asListed };

// Appends the non-trivial histories of the list (and the wall contacts).
void harvestHistories(const NeighbourList& list, const PairHistoryArrays& h,
                      const WallContactList& walls, const std::vector<std::uint64_t>& id,
                      const ImageTable& images, std::vector<PairHistory>& out,
                      HistoryFrame frame = HistoryFrame::canonical);

// Fills `h` (resized to the list) and the wall contacts' springs from the records;
// pairs without a record start from zero. A record kept as listed is copied unchanged
// into an entry of the same orientation and image, and converted otherwise.
void distributeHistories(const std::vector<PairHistory>& records, const NeighbourList& list,
                         PairHistoryArrays& h, WallContactList& walls,
                         const std::vector<std::uint64_t>& id, const ImageTable& images,
                         bool withRolling, bool withTorsion);

// Between two rebuilds without a re-sort the particles keep their slots, so the pairs
// of row i of the new list are found in row i of the old one: the springs are carried
// over without the id-keyed records of harvest and distribute, row by row (rows
// [rowLo, rowHi) by any thread; `h` sized to the new list beforehand). A pair whose
// particle was wrapped into the home cell goes through the canonical form, exactly as
// harvestHistories, rotateWrappedHistories and distributeHistories would take it.
struct CarryInput {
  const NeighbourList* oldList = nullptr;
  const PairHistoryArrays* oldHistories = nullptr;
  const NeighbourList* newList = nullptr;
  const std::vector<std::uint64_t>* id = nullptr;
  const std::vector<std::uint8_t>* wrapCode = nullptr;  // per slot: image code of the wrap, 0 = none
  const ImageTable* images = nullptr;
};
void carryHistories(const CarryInput& in, std::size_t rowLo, std::size_t rowHi, PairHistoryArrays& h);
// The same for the wall contacts (global frame; a wrapped particle's spring is rotated).
void carryWallHistories(const WallContactList& from, WallContactList& to,
                        const std::vector<std::uint8_t>& wrapCode, const ImageTable& images);

// One pair of the list as a record (false: nothing to keep), and a record into entry k.
bool harvestPair(const NeighbourList& list, const PairHistoryArrays& h, std::size_t k,
                 const std::vector<std::uint64_t>& id, const ImageTable& images,
                 HistoryFrame frame, PairHistory& r);
void placePair(PairHistory r, const NeighbourList& list, std::size_t k,
               const std::vector<std::uint64_t>& id, const ImageTable& images, PairHistoryArrays& h);

// Brings a record kept as listed into the canonical form (no-op for canonical ones).
void canonicalize(PairHistory& r, const ImageTable& images);

// Rotates the records whose lower-id particle was moved through image `code` when it
// was wrapped back into the home cell (idLow -> code, 0 = not wrapped).
void rotateWrappedHistories(std::vector<PairHistory>& records,
                            const std::vector<std::uint64_t>& wrappedIds,
                            const std::vector<std::uint8_t>& wrappedCodes, const ImageTable& images);

bool isTrivial(const PairHistory& h);
void sortHistories(std::vector<PairHistory>& records);

}  // namespace wetgran::dem
