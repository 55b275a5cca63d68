#include "dem/coarse_graining/bridgeEventCount.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "dem/coarse_graining/cylindricalBasis.hpp"

namespace wetgran::dem::cg {

void depositBridgeEvents(const std::vector<BridgeEvent>& events, const CylindricalGrid& grid, const Kernel& kernel,
                         BridgeEventSums& sums) {
  std::vector<CellWeight> w;
  for (const BridgeEvent& e : events) {
    kernel.weights(grid, radialCoordinate(e.centre), e.centre.z(), w);
    std::vector<double>& into = e.kind == BridgeEventKind::formed ? sums.formed : sums.ruptured;
    for (const CellWeight& cw : w) into[cw.cell] += cw.weight;
  }
}

void BridgeEventCount::offer(const Snapshot& s, bool afterFirstSample, bool sampled, const CylindricalGrid& grid,
                             const Kernel& kernel) {
  if (afterFirstSample && pendingProblem_.empty()) {
    const BridgeEventLog& log = s.bridgeEvents;
    std::ostringstream why;
    why.precision(17);
    if (!log.recorded) {
      why << "the snapshot at t = " << s.time << " s carries no bridge events (written before they were "
          << "counted, or by a program that does not count them)";
    } else if (!offered_ || log.since != lastTime_) {
      why << "the snapshot at t = " << s.time << " s carries the bridge events since t = " << log.since
          << " s, but the snapshot before it is at t = " << lastTime_ << " s (a snapshot file missing?)";
    }
    pendingProblem_ = why.str();
    if (pendingProblem_.empty()) depositBridgeEvents(log.events, grid, kernel, pending_);
  }
  if (sampled) {
    for (std::size_t c = 0; c < pending_.formed.size(); ++c) {
      counted_.formed[c] += pending_.formed[c];
      counted_.ruptured[c] += pending_.ruptured[c];
    }
    pending_ = BridgeEventSums(pending_.formed.size());
    if (problem_.empty()) problem_ = pendingProblem_;
    pendingProblem_.clear();
  }
  offered_ = true;
  lastTime_ = s.time;
}

void BridgeEventCount::deriveFields(Fields& f) const {
  const double span = f.timeEnd - f.timeStart;
  if (!problem_.empty()) {
    f.bridgeEvents = "not counted: " + problem_;
    return;
  }
  if (!(span > 0.0)) {
    f.bridgeEvents = "not counted: a single sample spans no time";
    return;
  }
  std::ostringstream note;
  note.precision(17);
  note << "counted by the engine from t = " << f.timeStart << " s to " << f.timeEnd << " s (" << span
       << " s, the first to the last sample)";
  f.bridgeEvents = note.str();
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t c = 0; c < f.volume.size(); ++c) {
    const double norm = 1.0 / (f.volume[c] * span);
    f.bridgeFormationRate[c] = counted_.formed[c] * norm;
    f.bridgeRuptureRate[c] = counted_.ruptured[c] * norm;
    // Per unit strain: divided by the local gammadot (Eq. 16); NaN where it is not > 0.
    const double g = f.gammadot[c];
    f.bridgeFormationsPerStrain[c] = g > 0.0 ? f.bridgeFormationRate[c] / g : nan;
    f.bridgeRupturesPerStrain[c] = g > 0.0 ? f.bridgeRuptureRate[c] / g : nan;
  }
}

}  // namespace wetgran::dem::cg
