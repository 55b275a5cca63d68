#pragma once
// The split-bottom rheometer, an experiment on the DEM engine (dem/engine/demEngine):
// a split-bottom cell configured by data (RunConfig), advanced step by step through
// fill -> settle -> shear. The command-line driver (dem/app) owns output, progress,
// checkpoints and signals; this class owns the protocol.
#include <cstdint>
#include <memory>

#include "dem/config/parameters.hpp"
#include "dem/core/snapshot.hpp"
#include "dem/experiments/splitBottom/confiningLid.hpp"
#include "dem/experiments/splitBottom/rheometerState.hpp"

namespace wetgran::dem {

class SplitBottomRheometer {
 public:
  // Builds the cell (rough walls of glued particles) and inserts the particles.
  explicit SplitBottomRheometer(const RunConfig& config);
  // Continues from a checkpointed state; the config must be the one that made it.
  SplitBottomRheometer(const RunConfig& config, const RheometerState& state);
  ~SplitBottomRheometer();
  SplitBottomRheometer(SplitBottomRheometer&&) noexcept;
  SplitBottomRheometer& operator=(SplitBottomRheometer&&) noexcept;

  // Advances up to `steps` time steps; stops early at a phase change so the driver
  // sees every transition. Returns the number of steps taken.
  std::int64_t advance(std::int64_t steps);

  Phase phase() const;
  std::int64_t step() const;
  double time() const;        // simulated time [s]
  double phaseTime() const;   // time since the current phase began [s]
  double timeStep() const;    // [s]
  double kineticEnergy() const;  // of the free particles [J]
  std::size_t particleCount() const;   // all, walls included
  std::size_t freeParticleCount() const;
  std::size_t listRebuilds() const;    // neighbour-list rebuilds of this object's engine

  // The liquid-bridge events (formed, ruptured; Eq. 12) since the last call, for the
  // snapshot file being written: the first call starts the engine's recording and returns
  // an empty log from now. Counting only: the trajectory is the same with or without it.
  BridgeEventLog takeBridgeEvents();
  // Stops the recording and drops what it holds (no snapshot file will take it).
  void stopBridgeEvents();

  // The confining lid (confiningLid.hpp), or none (null, a free surface); its reading
  // now, and the reading for a snapshot file: the mean force since the previous take.
  const ConfiningLid* lid() const;
  LidReading lidReading() const;
  LidReading takeLidForce();

  RheometerState captureState() const;  // for checkpoints
  Snapshot snapshot() const;             // positions, velocities, contacts (for output/CG)
  const Particles& particles() const;    // the engine's arrays now, read only (in-run checks)
  double wallAngularVelocity() const;    // Omega of the rotating walls now [rad/s] (0 but in shear)
  const RunConfig& config() const;  // as given, with k_n from kappa (contactStiffness.hpp)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wetgran::dem
