#pragma once
// Time averaging of the micro-macro transition (paper 4.1: Delta t = 5 s, dt = 0.05 s):
// the same object serves on-line (fed by the engine's driver during the shear phase)
// and off-line (fed with the saved snapshots of a run folder), so both give the same
// numbers. It takes a snapshot only if its shear time lies in
// [averaging.start, averaging.end] and is at or after the next sampling instant
// start + k * interval (within 1 % of the interval): the caller may offer every
// snapshot it has, denser or sparser than the interval. The liquid-bridge events that
// the snapshots carry are counted from every snapshot offered, sampled or not, between the
// first and the last sample (bridgeEventCount.hpp): offer them in time order.
#include <cstddef>

#include "dem/coarse_graining/bridgeEventCount.hpp"
#include "dem/coarse_graining/cellSums.hpp"
#include "dem/coarse_graining/cylindricalGrid.hpp"
#include "dem/coarse_graining/fields.hpp"
#include "dem/coarse_graining/kernel.hpp"
#include "dem/config/parameters.hpp"
#include "dem/core/snapshot.hpp"

namespace wetgran::dem::cg {

class TimeAverage {
 public:
  // Throws std::invalid_argument naming the TOML key ([averaging], [cell], [material]) that is out of range.
  explicit TimeAverage(const RunConfig& config);

  // Returns nothing; a snapshot outside the window or before the next sampling
  // instant is skipped (see wouldSample). Throws std::invalid_argument for a
  // malformed snapshot (arrays of different length, contacts naming missing particles).
  void add(const Snapshot& snapshot);
  bool wouldSample(double shearTime) const;
  std::size_t sampleCount() const { return samples_; }

  // Eq. 13-21 from the samples so far. Throws std::runtime_error if there are none.
  Fields evaluate() const;

  const CylindricalGrid& grid() const { return grid_; }
  const RunConfig& config() const { return config_; }

 private:
  RunConfig config_;
  CylindricalGrid grid_;
  Kernel kernel_;
  CellSums sums_;
  BridgeEventCount events_;
  std::size_t samples_ = 0;
  double nextSample_;
  double firstTime_ = 0.0, lastTime_ = 0.0;  // simulated times of the first and last sample
  double shearStartTime_ = 0.0;
};

}  // namespace wetgran::dem::cg
