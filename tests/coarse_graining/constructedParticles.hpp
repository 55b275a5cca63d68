#pragma once
// Constructed particle sets with exact answers for the coarse-graining tests.
#include <cmath>
#include <random>

#include "dem/config/parameters.hpp"
#include "dem/core/snapshot.hpp"

namespace wetgran::dem::cg::test {

constexpr double pi = 3.14159265358979323846;

// A quarter ring r in [20, 60] mm, grid 10 x 5 cells of 4 mm (z up to 1.25 * 16 mm),
// sampling every 0.1 s over [0, 1] s, no cell flagged for walls or particle counts.
inline RunConfig smallConfig() {
  RunConfig c;
  c.cell.innerRadius = 0.020;
  c.cell.splitRadius = 0.040;
  c.cell.outerRadius = 0.060;
  c.cell.fillHeight = 0.016;
  c.cell.sectorAngle = Angle::fromDegrees(90.0);
  c.averaging.start = 0.0;
  c.averaging.end = 1.0;
  c.averaging.interval = 0.1;
  c.averaging.radialCellSize = 0.004;
  c.averaging.verticalCellSize = 0.004;
  c.averaging.minParticles = 1.0;
  c.averaging.minStrainRate = 0.0;
  c.averaging.wallExclusion = 0.0;
  c.averaging.kernel = AveragingKernel::centreInVolume;
  return c;
}

inline Vec3 cylindricalPoint(double r, double phi, double z) {
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

// Appends a particle; returns its index.
inline std::uint32_t addParticle(Snapshot& s, const Vec3& x, const Vec3& v, double radius = 0.5e-3,
                                 double mass = 1e-6, Mobility mobility = Mobility::free) {
  s.id.push_back(s.id.size());
  s.mobility.push_back(mobility);
  s.radius.push_back(radius);
  s.mass.push_back(mass);
  s.position.push_back(x);
  s.velocity.push_back(v);
  s.angularVelocity.push_back(Vec3::Zero());
  return static_cast<std::uint32_t>(s.id.size() - 1);
}

// A contact between i and j with force f on i, branch vectors to the midpoint.
inline void addContact(Snapshot& s, std::uint32_t i, std::uint32_t j, const Vec3& f,
                       const Vec3& capillary = Vec3::Zero()) {
  ContactRecord c;
  c.i = i;
  c.j = j;
  c.force = f;
  c.capillaryForce = capillary;
  const Vec3 mid = 0.5 * (s.position[i] + s.position[j]);
  c.branchI = mid - s.position[i];
  c.branchJ = mid - s.position[j];
  c.overlap = 0.0;
  s.contacts.push_back(c);
}

// Uniformly distributed free particles in the quarter ring of `config`, below zTop,
// moving with angular velocity omega(r, z) about the axis.
template <class Omega>
Snapshot randomRotatingParticles(const RunConfig& config, std::size_t n, double zTop, Omega omega,
                                 unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double ri = config.cell.innerRadius, ro = config.cell.outerRadius;
  const double sector = config.cell.sectorAngle.radians();
  Snapshot s;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = std::sqrt(ri * ri + u01(rng) * (ro * ro - ri * ri));  // uniform in area
    const double phi = u01(rng) * sector, z = u01(rng) * zTop;
    const Vec3 x = cylindricalPoint(r, phi, z);
    const Vec3 v = omega(r, z) * Vec3(-x.y(), x.x(), 0.0);
    addParticle(s, x, v, 0.5e-3, 1e-6 * (0.5 + u01(rng)));
  }
  return s;
}

}  // namespace wetgran::dem::cg::test
