#pragma once
// The complete dynamic state of a run: what a checkpoint stores and `resume` restores.
// Restoring it must continue the same trajectory bit for bit (fixed thread count), so
// nothing the next step depends on may be left out of it.
#include <cstdint>
#include <vector>

#include "dem/core/particles.hpp"
#include "dem/core/vector.hpp"

namespace wetgran::dem {

enum class Phase : std::uint8_t { fill = 0, settle = 1, shear = 2, done = 3 };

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

struct SimulationState {
  Particles particles;                // in the engine's current slot order
  std::vector<PairHistory> histories; // sorted by (idLow, idHigh) for reproducible files
  Phase phase = Phase::fill;
  std::int64_t step = 0;
  double time = 0.0;        // simulated time [s]
  double phaseStartTime = 0.0;  // simulated time at which the current phase began [s]
  double wallAngle = 0.0;   // rotation angle of the rotating walls [rad]
  // Neighbour-list state (dem/simulation/demSystem.hpp): the positions at the last list
  // rebuild (slot order) and the steps since the last spatial re-sort. With them a
  // resumed run rebuilds exactly the list the uninterrupted run is using, so the force
  // sums keep their order and the continuation is bit-identical.
  std::vector<Vec3> neighbourReference;
  std::int64_t stepsSinceResort = 0;
};

}  // namespace wetgran::dem
