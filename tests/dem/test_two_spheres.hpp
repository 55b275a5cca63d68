#pragma once
// Two spheres of radius R on the x axis for the capillary tests: a static wall particle
// (id 10) at the origin and a free one (id 11) at x with velocity (vx, 0, 0), so heavy
// (1e30 kg) that the forces do not deflect it: it moves as it is told, and the force
// on it is the pair's force at the gap it is given.
#include <cstdint>

#include "dem/engine/demEngine.hpp"

namespace wetgran::dem::testing {

// No gravity, one thread, a fixed step of 1e-5 s, liquid bridges of the given law.
inline DemEngineSettings twoSphereSettings(CapillaryLaw law, double bridgeVolume) {
  DemEngineSettings s;
  s.gravity.setZero();
  s.threads = 1;
  s.timeStep = 1e-5;
  s.capillary.law = law;
  s.capillary.bridgeVolume = bridgeVolume;
  return s;
}

inline Particles twoSpheres(double radius, double x, double vx) {
  Particles p;
  const double heavy = 1e30;
  for (int k = 0; k < 2; ++k) {
    p.id.push_back(std::uint64_t(10 + k));
    p.mobility.push_back(k == 0 ? Mobility::staticWall : Mobility::free);
    p.radius.push_back(radius);
    p.mass.push_back(heavy);
    p.inertia.push_back(heavy * radius * radius);
    p.position.push_back(Vec3(k == 0 ? 0.0 : x, 0.0, 0.0));
    p.velocity.push_back(Vec3(k == 0 ? 0.0 : vx, 0.0, 0.0));
    p.angularVelocity.push_back(Vec3::Zero());
  }
  return p;
}

// The free sphere's slot (the engine may re-sort).
inline std::size_t mover(const DemEngine& e) { return e.particles().id[0] == 11 ? 0 : 1; }

// The surface gap s of the two (negative in overlap).
inline double gap(const DemEngine& e, double radius) {
  const auto& q = e.particles();
  return (q.position[1] - q.position[0]).norm() - 2.0 * radius;
}

}  // namespace wetgran::dem::testing
