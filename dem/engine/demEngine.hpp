#pragma once
// The DEM engine, knowing nothing of any experiment: particles, the contact laws
// (Eq. 6-12, dem/interaction), a Verlet neighbour list with per-pair history, periodic
// boundaries (none, a sector about z, or Cartesian in x), optional planar walls,
// kinematic wall particles, and the time step (Eq. 4-5). The experiments in
// dem/experiments drive it (the split-bottom rheometer, the capillary bridge test), as
// does the LIGGGHTS peer slab in bench/.
//
// Threads and determinism: threads own contiguous particle ranges (balanced by pair
// count at each rebuild); a pair is computed by the owner of its first particle, and
// contributions to particles of another range go to that thread's spill buffer, merged
// afterwards in a fixed order. No atomics; for a fixed thread count every run gives
// the same bits. See docs/dem-engine.md.
#include <cstdint>
#include <memory>
#include <vector>

#include "dem/core/bridgeEvent.hpp"
#include "dem/core/particles.hpp"
#include "dem/core/snapshot.hpp"
#include "dem/geometry/periodicBoundary.hpp"
#include "dem/geometry/planarWall.hpp"
#include "dem/integration/velocityVerlet.hpp"
#include "dem/core/pairHistory.hpp"
#include "dem/interaction/contactLaws.hpp"

namespace wetgran::dem {

struct DemEngineSettings {
  ContactParameters contact;
  CapillaryParameters capillary;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);
  double timeStep = 0.0;    // [s]; 0 = t_c/50 of the lightest particle; > t_c/10 throws
  double skin = 0.2e-3;     // Verlet skin [m]
  int resortInterval = 1000;  // steps; particles re-sorted in cell order at the first
                              // list rebuild after this many steps (0 = never)
  int threads = 0;          // 0 = omp_get_max_threads()
  // The list's displacement test in a frame that moves with the walls
  // (dem/engine/listFrame.hpp); off: in the lab frame, as before (the benchmark's baseline).
  bool movingListFrame = true;
  PeriodicBoundary periodic;
  std::vector<PlanarWall> walls;
  WallMotion wallMotion;    // motion of the Mobility::rotatingWall particles
};

// What the neighbour list and scheduling need to continue bit for bit.
struct DemListState {
  std::vector<Vec3> reference;  // positions at the last rebuild, slot order
  std::int64_t stepsSinceResort = 0;
  // Steps since the last rebuild: how far the frame of the displacement test has moved
  // (dem/engine/listFrame.hpp). 0 from a checkpoint written before it was stored: still
  // a valid test, only not the uninterrupted run's decisions.
  std::int64_t stepsSinceRebuild = 0;
};

class DemEngine {
 public:
  // Fresh start: particles in any order; their force/torque are computed here.
  DemEngine(const DemEngineSettings& settings, Particles particles);
  // Continuation: particles (with force/torque of the last step), histories (any frame)
  // and the list state exactly as exported by exportState().
  DemEngine(const DemEngineSettings& settings, Particles particles,
            const std::vector<PairHistory>& histories, const DemListState& list);
  ~DemEngine();
  DemEngine(DemEngine&&) noexcept;
  DemEngine& operator=(DemEngine&&) noexcept;

  void step();                   // one time step
  void run(std::int64_t steps);  // `steps` time steps

  const Particles& particles() const;
  // Direct access for set-up between steps (e.g. setting velocities); the next step
  // starts from what is there. Moving particles by more than half the skin is not
  // seen until the next list rebuild.
  Particles& mutableParticles();

  void setWallMotion(const WallMotion& motion);  // takes effect from the next step
  const WallMotion& wallMotion() const;
  // The lid grains' vertical velocity alone, from the next step (cheap: set each step).
  void setLidVelocity(double velocity);

  double timeStep() const;
  double time() const;          // simulated time since construction (or as restored)
  void setTime(double t);
  std::int64_t stepCount() const;
  void setStepCount(std::int64_t steps);
  int threads() const;

  // Diagnostics.
  double kineticEnergy() const;  // translational + rotational, free particles [J]
  std::size_t freeParticleCount() const;
  std::size_t contactCount() const;     // pairs with delta > 0 (incl. wall particles)
  std::size_t bridgeCount() const;      // intact capillary bridges
  std::size_t rebuildCount() const;
  std::size_t memoryBytes() const;      // particles + list + histories

  // Export for checkpoints (histories as listed, PairHistory::storedImage, sorted by id pair).
  std::vector<PairHistory> histories() const;
  DemListState listState() const;

  // Liquid-bridge events (Eq. 12: a bridge forms at contact, ruptures beyond s_crit),
  // recorded while recording is on (off at construction) in a wet run, for the event
  // densities of coarse graining. Counting only: the trajectory is the same either way.
  void setBridgeEventRecording(bool on);
  bool bridgeEventRecording() const;
  // The events recorded since the last take, in the order of the steps (within a step,
  // in thread order), and forgets them.
  std::vector<BridgeEvent> takeBridgeEvents();
  const std::vector<BridgeEvent>& bridgeEvents() const;  // not yet taken
  void restoreBridgeEvents(std::vector<BridgeEvent> events);  // resume: those not yet taken

  // Interacting pairs now (contacts and intact bridges), forces evaluated at the current
  // positions, velocities and springs; indices are current slots.
  std::vector<ContactRecord> contacts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wetgran::dem
