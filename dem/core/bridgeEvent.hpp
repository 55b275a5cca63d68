#pragma once
// A change of a pair's liquid bridge (paper Eq. 11-12): it forms when the two particles
// touch, and ruptures when their gap grows beyond the rupture distance s_crit. The engine
// records these (dem/engine/demEngine.hpp, while asked to), snapshots and checkpoints
// carry the events since the previous snapshot (dem/io/bridgeEventColumns), and coarse
// graining turns them into event densities per unit volume, time and strain
// (dem/coarse_graining/bridgeEventSums, docs/coarse-graining.md).
#include <cstdint>
#include <vector>

#include "dem/core/vector.hpp"

namespace wetgran::dem {

enum class BridgeEventKind : std::uint8_t {
  formed = 1,    // the pair touched (overlap >= 0) and had no bridge: one forms (Eq. 12)
  ruptured = 2,  // the gap s passed s_crit (Eq. 12): the bridge is gone
};

struct BridgeEvent {
  double time = 0.0;           // simulated time of the step that changed the bridge [s]
  Vec3 centre = Vec3::Zero();  // midpoint of the two particle centres, in the first particle's frame [m]
  BridgeEventKind kind = BridgeEventKind::formed;
};

// The events of an interval of simulated time (since, until]: what a snapshot carries
// (the events since the previous snapshot file) and a checkpoint keeps (those since the
// last snapshot file, not yet in any file).
struct BridgeEventLog {
  bool recorded = false;  // false: nobody counted (older files, or recording was off)
  double since = 0.0;     // simulated time from which the events are counted [s]
  std::vector<BridgeEvent> events;
};

}  // namespace wetgran::dem
