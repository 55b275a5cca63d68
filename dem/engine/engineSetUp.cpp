#include "dem/engine/engineSetUp.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dem/interaction/contactDuration.hpp"
#include "dem/interaction/contactLaws.hpp"

namespace wetgran::dem {

void checkParticles(const Particles& p) {
  const std::size_t n = p.size();
  if (p.mobility.size() != n || p.radius.size() != n || p.mass.size() != n ||
      p.inertia.size() != n || p.position.size() != n || p.velocity.size() != n ||
      p.angularVelocity.size() != n)
    throw std::invalid_argument("DemEngine: particle arrays of different lengths");
  if (n >= (std::size_t(1) << 32)) throw std::invalid_argument("DemEngine: more than 2^32 particles");
  for (std::size_t i = 0; i < n; ++i)
    if (!(p.radius[i] > 0.0) || !(p.mass[i] > 0.0) || !(p.inertia[i] > 0.0)) {
      std::ostringstream m;
      m << "DemEngine: particle " << p.id[i] << " has a non-positive radius, mass or inertia";
      throw std::invalid_argument(m.str());
    }
}

void checkPlanarWalls(std::vector<PlanarWall>& walls) {
  if (walls.size() > 1000) throw std::invalid_argument("DemEngine: at most 1000 planar walls");
  for (PlanarWall& w : walls) {
    if (!(w.normal.norm() > 0.0)) throw std::invalid_argument("DemEngine: planar wall with zero normal");
    w.normal.normalize();
  }
}

double chooseEngineTimeStep(const DemEngineSettings& s, const Particles& p) {
  double mMin = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mobility[i] == Mobility::free) mMin = std::min(mMin, p.mass[i]);
  if (mMin == 1e300)
    for (double m : p.mass) mMin = std::min(mMin, m);
  if (mMin == 1e300) mMin = 1.0;
  return chooseTimeStep(s.timeStep, s.contact.normal.stiffness, s.contact.normal.damping, mMin);
}

PairLaw enginePairLaw(const DemEngineSettings& s, const Particles& p, double dt) {
  PairLaw law = makePairLaw(s.contact, s.capillary, dt);
  if (s.capillary.law == CapillaryLaw::willettFull) {
    // Monodisperse: one set of coefficients; otherwise per pair.
    const auto [rmin, rmax] = std::minmax_element(p.radius.begin(), p.radius.end());
    law.fullPerPair = p.size() > 0 && *rmin != *rmax;
    if (p.size() > 0)
      law.full = willettFullCoefficients(s.capillary.bridgeVolume, *rmin, law.contactAngleRad);
  }
  return law;
}

double extraInteractionRange(const DemEngineSettings& s, const Particles& p) {
  const double rMin = p.size() ? *std::min_element(p.radius.begin(), p.radius.end()) : 1.0;
  return capillaryLawRow(s.capillary.law).reach(s.capillary, rMin);
}

double listingCutOff(const Particles& p, double extraRange, double skin) {
  const double rMax = p.size() ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
  return 2.0 * rMax + extraRange + skin;
}

void checkPeriodic(const PeriodicBoundary& periodic, const Particles& p, double cut) {
  if (periodic.kind == PeriodicKind::cartesianX && !(periodic.length > 2.0 * cut))
    throw std::invalid_argument("DemEngine: the x period must exceed twice the interaction range");
  if (periodic.kind == PeriodicKind::rotationalZ) {
    if (!(periodic.angle > 0.0) || periodic.angle > M_PI)
      throw std::invalid_argument("DemEngine: a periodic sector must have 0 < angle <= 180 deg");
    // A particle must never see two images of the same partner.
    double rho = 1e300;
    for (const Vec3& x : p.position) rho = std::min(rho, std::hypot(x.x(), x.y()));
    if (!p.position.empty() && 2.0 * rho * std::sin(0.5 * periodic.angle) <= 2.0 * cut) {
      std::ostringstream m;
      m << "DemEngine: the sector of " << periodic.angle * 180.0 / M_PI
        << " deg is too narrow at radius " << rho << " m for the interaction range " << cut
        << " m (the arc must exceed twice the range)";
      throw std::invalid_argument(m.str());
    }
  }
}

}  // namespace wetgran::dem
