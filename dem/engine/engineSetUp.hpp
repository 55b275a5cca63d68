#pragma once
// What DemEngine checks and chooses once, when it is built: the particles and walls it
// is given, the time step (t_c/50 of the lightest free particle unless one is asked
// for), the pair law with its precomputed constants, and the interaction range that
// the periodic boundaries must leave room for.
#include <vector>

#include "dem/core/particles.hpp"
#include "dem/engine/demEngine.hpp"
#include "dem/interaction/pairForceKernel.hpp"

namespace wetgran::dem {

// Throws std::invalid_argument naming the particle or array that is wrong.
void checkParticles(const Particles& p);

// Normalises the walls' normals; throws for a zero normal or more than 1000 walls.
void checkPlanarWalls(std::vector<PlanarWall>& walls);

// Time step from t_c of two of the lightest free particles (contactDuration.hpp).
double chooseEngineTimeStep(const DemEngineSettings& s, const Particles& p);

// The pair kernel's law, with the full Willett coefficients of a monodisperse packing.
PairLaw enginePairLaw(const DemEngineSettings& s, const Particles& p, double dt);

// How far beyond touching the laws act (their reach, contactLaws.hpp), for the
// smallest particle.
double extraInteractionRange(const DemEngineSettings& s, const Particles& p);

// Listing distance of the largest pair: 2 R_max + extra range + skin.
double listingCutOff(const Particles& p, double extraRange, double skin);

// A periodic image must lie beyond the listing distance (no particle sees two images
// of one partner); throws with the numbers otherwise.
void checkPeriodic(const PeriodicBoundary& periodic, const Particles& p, double cut);

}  // namespace wetgran::dem
