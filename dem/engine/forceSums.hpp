#pragma once
// The force and torque sums of all particles (Eq. 4-6) from the pair kernel's blocks
// (dem/interaction/pairForceKernel) and the wall contacts, by the team of threads of
// the caller's parallel region. Threads own the particle ranges of ThreadRanges; a pair
// is summed by the owner of its first particle, and what it gives a particle of another
// range goes to the thread's spill buffer, merged afterwards in thread order: no
// atomics, the same bits on every run with the same thread count.
#include <memory>
#include <vector>

#include "dem/core/bridgeEvent.hpp"
#include "dem/core/particles.hpp"
#include "dem/engine/threadRanges.hpp"
#include "dem/geometry/planarWall.hpp"
#include "dem/interaction/pairForceKernel.hpp"
#include "dem/neighbour/contactHistory.hpp"
#include "dem/neighbour/neighbourList.hpp"

namespace wetgran::dem {

// What one evaluation reads (and the histories it updates).
struct ForceSumsInput {
  const NeighbourList* list = nullptr;
  PairHistoryArrays* histories = nullptr;
  WallContactList* wallContacts = nullptr;
  const std::vector<PlanarWall>* walls = nullptr;
  const ImageTable* images = nullptr;
  const PairLaw* law = nullptr;
  const ContactParameters* contact = nullptr;
  const ThreadRanges* ranges = nullptr;
  Vec3 gravity = Vec3::Zero();
  bool withRolling = false, withTorsion = false;
  // Note each bridge that forms or ruptures in this evaluation (takeBridgeEvents).
  bool recordBridgeEvents = false;
};

class ForceSums {
 public:
  explicit ForceSums(int threads = 1);

  // Inside a parallel region of `nt` threads: thread `tid` does the ranges tid,
  // tid + nt, ... . Ends with each range's sums complete, after one barrier.
  void computeInRegion(Particles& p, const ForceSumsInput& in, int tid, int nt);

  // Outside the parallel region: appends the bridge events noted since the last call
  // (ForceSumsInput::recordBridgeEvents) to `out` with time `time`, in thread order
  // (the same order on every run with the same thread count), and forgets them.
  void takeBridgeEvents(double time, std::vector<BridgeEvent>& out);

 private:
  struct Spill {
    std::uint32_t j;
    Vec3 f;
    Vec3 t;
  };
  // The force and torque sums of the row being summed (scatterBlock).
  struct RowSums {
    static constexpr std::uint32_t none = ~std::uint32_t(0);
    std::uint32_t particle = none;
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    void flush(Particles& p) const;
  };
  void sumRange(Particles& p, const ForceSumsInput& in, int t);
  static void scatterBlock(Particles& p, const NeighbourList& list, const ImageTable& images,
                           const PairBlockResult& out, std::size_t k0, std::size_t k1, std::size_t hi,
                           RowSums& row, std::vector<Spill>& spill);
  void mergeSpills(Particles& p, const ForceSumsInput& in, int t) const;
  void noteBridgeChanges(const Particles& p, const ForceSumsInput& in, std::size_t k0, std::size_t k1,
                         const std::uint8_t* before, int t);

  int threads_;
  std::vector<std::vector<Spill>> spills_;
  std::vector<std::unique_ptr<PairBlockResult>> blocks_;
  std::vector<std::vector<BridgeEvent>> events_;  // per thread, times filled in by takeBridgeEvents
};

}  // namespace wetgran::dem
