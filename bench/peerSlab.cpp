#include "bench/peerSlab.hpp"

#include <cmath>

namespace wetgran::bench {

PeerSlab makePeerSlab(const PeerPacking& packing, const PeerParameters& peer) {
  PeerSlab slab;
  dem::DemEngineSettings& s = slab.settings;
  s.contact.normal.stiffness = peer.normalStiffness;
  s.contact.tangential.stiffness = peer.tangentialStiffness;
  s.contact.normal.damping = peer.normalDamping;
  s.contact.tangential.damping = peer.tangentialDamping;
  s.contact.tangential.friction = peer.frictionCoefficient;
  // LIGGGHTS' hooke/stiffness has neither rolling nor torsion resistance, nor cohesion.
  s.contact.rolling.stiffness = 0.0;
  s.contact.torsion.stiffness = 0.0;
  s.capillary.law = dem::CapillaryLaw::none;
  if (peer.wet) {
    // Willett's simple form (Eq. 11-12) with LIGGGHTS' bridge volume and contact angle:
    // the laws differ (in.bench_wet), the liquid and its amount do not.
    s.capillary.law = dem::CapillaryLaw::willettSimple;
    s.capillary.surfaceTension = peer.surfaceTension;
    s.capillary.contactAngle = peer.contactAngle;
    s.capillary.bridgeVolume = peerBridgeVolume(peer, 0.5 * packing.diameter.front());
  }
  s.gravity = dem::Vec3(0.0, 0.0, -peer.gravity);
  s.timeStep = peer.timeStep;
  s.skin = peer.skin;
  s.periodic.kind = dem::PeriodicKind::cartesianX;
  s.periodic.origin = packing.boxLow.x();
  s.periodic.length = packing.lengthX();
  const dem::Vec3 drive(peer.shearVelocity, 0.0, 0.0);
  s.walls = {
      {dem::Vec3::UnitZ(), 0.0, dem::Vec3::Zero()},             // zwall: bottom plane
      {dem::Vec3::UnitY(), 0.0, dem::Vec3::Zero()},             // ywall0: inner side, at rest
      {-dem::Vec3::UnitY(), -peer.widthY, drive},               // ywall1: outer side, shearing
  };
  s.wallMotion.kind = dem::WallMotion::Kind::translation;
  s.wallMotion.velocity = drive;

  dem::Particles& p = slab.particles;
  const std::size_t n = packing.size();
  p.id = packing.id;
  p.mobility.resize(n);
  p.radius.resize(n);
  p.mass.resize(n);
  p.inertia.resize(n);
  p.position = packing.position;
  p.velocity = packing.velocity;
  p.angularVelocity = packing.angularVelocity;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = 0.5 * packing.diameter[i];
    p.radius[i] = r;
    p.mass[i] = packing.density[i] * 4.0 / 3.0 * M_PI * r * r * r;
    p.inertia[i] = 0.4 * p.mass[i] * r * r;
    // in.bench's groups: `region rbot ... z < zb`, `region rbotm ... y > ys` (LIGGGHTS
    // regions include their boundary; a particle exactly on it is vanishingly unlikely).
    const bool bottom = packing.position[i].z() <= peer.bottomLayerTop;
    const bool moving = packing.position[i].y() >= peer.splitY;
    p.mobility[i] = !bottom ? dem::Mobility::free
                            : moving ? dem::Mobility::rotatingWall : dem::Mobility::staticWall;
    if (bottom) ++(moving ? slab.movingBottom : slab.staticBottom);
  }
  return slab;
}

}  // namespace wetgran::bench
