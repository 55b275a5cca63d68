#include "dem/experiments/splitBottom/staticBottomRotation.hpp"

#include <cmath>
#include <cstdio>

namespace wetgran::dem {

StaticBottomRegion staticBottomRegion(const RunConfig& config) {
  const double d = config.material.diameter;
  StaticBottomRegion region;
  region.rMin = config.cell.innerRadius + 2.0 * d;
  region.rMax = config.cell.splitRadius - 2.0 * d;
  region.zMin = config.averaging.wallExclusion;
  region.zMax = region.zMin + 4.0 * d;
  return region;
}

std::string describe(const StaticBottomRegion& g) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%.3g mm < r < %.3g mm, %.3g mm <= z <= %.3g mm", g.rMin * 1e3, g.rMax * 1e3,
                g.zMin * 1e3, g.zMax * 1e3);
  return buffer;
}

StaticBottomRotation staticBottomRotation(const Particles& p, const StaticBottomRegion& region, double Omega) {
  StaticBottomRotation out;
  if (!(Omega > 0.0) || region.empty()) return out;
  double mass = 0.0, angular = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.mobility[i] != Mobility::free) continue;
    const Vec3& x = p.position[i];
    const double r2 = x.x() * x.x() + x.y() * x.y();
    if (!region.contains(std::sqrt(r2), x.z())) continue;
    const Vec3& v = p.velocity[i];
    angular += p.mass[i] * (x.x() * v.y() - x.y() * v.x()) / r2;
    mass += p.mass[i];
    ++out.particles;
  }
  if (out.particles > 0 && mass > 0.0) out.omegaRatio = angular / mass / Omega;
  return out;
}

}  // namespace wetgran::dem
