#pragma once
// The liquid-bridge events of the averaging window (a bridge forms at contact and
// ruptures beyond s_crit, paper Eq. 12): the engine records them between snapshots, each
// snapshot file carries those since the previous one (dem/core/bridgeEvent.hpp), and this
// count deposits them per cell, with the particles' kernel, at the midpoint of the pair.
// Only the events between the first and the last sample count, so that the rate is
// events / (Delta V (t_last - t_first)); divided by the local gammadot (Eq. 16) it is the
// number of events per unit volume and unit strain.
//
// The chain of snapshots must be whole: every snapshot offered after the first sample
// must carry the events since the one offered before it. A snapshot without events
// (older files, a run without recording) or a gap in the chain (a file missing between
// two others) leaves the event fields NaN, with the reason in Fields::bridgeEvents.
// On-line and off-line averaging see the same chain of files, so they give the same numbers.
#include <cstddef>
#include <string>
#include <vector>

#include "dem/coarse_graining/cylindricalGrid.hpp"
#include "dem/coarse_graining/fields.hpp"
#include "dem/coarse_graining/kernel.hpp"
#include "dem/core/snapshot.hpp"

namespace wetgran::dem::cg {

// Events per cell: sums of kernel weights of the pairs' midpoints.
struct BridgeEventSums {
  std::vector<double> formed, ruptured;
  explicit BridgeEventSums(std::size_t cells = 0) : formed(cells, 0.0), ruptured(cells, 0.0) {}
};

void depositBridgeEvents(const std::vector<BridgeEvent>& events, const CylindricalGrid& grid, const Kernel& kernel,
                         BridgeEventSums& sums);

class BridgeEventCount {
 public:
  explicit BridgeEventCount(std::size_t cells) : counted_(cells), pending_(cells) {}

  // A snapshot offered to the average (in time order, sampled or not). Its events are
  // kept pending from the first sample on; `sampled`: it is a sample, so the pending
  // events (up to its time) belong to the window.
  void offer(const Snapshot& s, bool afterFirstSample, bool sampled, const CylindricalGrid& grid,
             const Kernel& kernel);

  // Fills the event fields of `f` (f.gammadot, f.volume, f.timeStart, f.timeEnd set).
  void deriveFields(Fields& f) const;

 private:
  BridgeEventSums counted_, pending_;
  std::string problem_, pendingProblem_;  // why the window's count is not whole ("" if it is)
  bool offered_ = false;
  double lastTime_ = 0.0;  // simulated time of the last snapshot offered
};

}  // namespace wetgran::dem::cg
