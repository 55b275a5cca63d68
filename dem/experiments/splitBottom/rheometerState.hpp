#pragma once
// The complete dynamic state of a split-bottom rheometer run: what a checkpoint stores
// and `resume` restores.
// Restoring it must continue the same trajectory bit for bit (fixed thread count), so
// nothing the next step depends on may be left out of it.
#include <cstdint>
#include <vector>

#include "dem/core/bridgeEvent.hpp"
#include "dem/core/pairHistory.hpp"
#include "dem/core/particles.hpp"
#include "dem/core/vector.hpp"
#include "dem/experiments/splitBottom/confiningLid.hpp"

namespace wetgran::dem {

enum class Phase : std::uint8_t { fill = 0, settle = 1, shear = 2, done = 3 };

struct RheometerState {
  Particles particles;                // in the engine's current slot order
  std::vector<PairHistory> histories; // sorted by (idLow, idHigh) for reproducible files
  Phase phase = Phase::fill;
  std::int64_t step = 0;
  double time = 0.0;        // simulated time [s]
  double phaseStartTime = 0.0;  // simulated time at which the current phase began [s]
  double wallAngle = 0.0;   // rotation angle of the rotating walls [rad]
  // Duration of the fill phase [s] (free fall from the top of the fill) while in the
  // fill, 0 after it: a run resumed in the fill phase needs it. A state without it
  // (a checkpoint older than /state fillDuration) makes resume draw the fill's positions again
  // (splitBottomRheometer.cpp, resumedFillDuration).
  double fillDuration = 0.0;
  // Neighbour-list state (dem/engine/demEngine.hpp): the positions at the last list
  // rebuild (slot order) and the steps since the last spatial re-sort. With them a
  // resumed run rebuilds exactly the list the uninterrupted run is using, so the force
  // sums keep their order and the continuation is bit-identical.
  std::vector<Vec3> neighbourReference;
  std::int64_t stepsSinceResort = 0;
  std::int64_t stepsSinceRebuild = 0;  // the frame of the list's displacement test
  // The liquid-bridge events recorded since the last snapshot file (recorded: recording
  // is on; since: that file's time), which no file holds yet: a resumed run puts them
  // into its next snapshot, so no event is lost or counted twice. Counting only; the
  // trajectory does not depend on it.
  BridgeEventLog bridgeEvents;
  // The confining lid's height, velocity and force sum since the last sample (zeros
  // without a lid).
  LidState lid;
};

}  // namespace wetgran::dem
