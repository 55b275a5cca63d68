#include "dem/experiments/capillaryBridge/capillaryBridgeValidation.hpp"

#include <cmath>
#include <stdexcept>

#include "dem/interaction/ruptureDistance.hpp"
#include "dem/engine/demEngine.hpp"

namespace wetgran::dem {

std::vector<CapillaryValidationRow> runCapillaryValidation(const CapillaryValidationSetup& setup) {
  if (!(setup.radius > 0.0) || !(setup.separationSpeed > 0.0) || !(setup.timeStep > 0.0) ||
      setup.rowInterval < 1)
    throw std::invalid_argument("capillary validation: radius, speed, time step must be > 0");
  std::vector<CapillaryValidationRow> rows;
  const double r = setup.radius;
  for (double volume : setup.bridgeVolumes) {
    DemEngineSettings s;
    s.gravity.setZero();
    s.threads = 1;
    s.timeStep = setup.timeStep;
    s.capillary.law = setup.law;
    s.capillary.surfaceTension = setup.surfaceTension;
    s.capillary.contactAngle = setup.contactAngle;
    s.capillary.bridgeVolume = volume;
    Particles p;
    // Sphere 0 glued at the origin; sphere 1 touching it (s = 0), driven along +x.
    const double heavy = 1e30;  // a driven body: the bridge does not slow it down
    for (int k = 0; k < 2; ++k) {
      p.id.push_back(std::uint64_t(k));
      p.mobility.push_back(k == 0 ? Mobility::staticWall : Mobility::free);
      p.radius.push_back(r);
      p.mass.push_back(heavy);
      p.inertia.push_back(0.4 * heavy * r * r);
      p.position.push_back(Vec3(k == 0 ? 0.0 : 2.0 * r, 0.0, 0.0));
      p.velocity.push_back(Vec3(k == 0 ? 0.0 : setup.separationSpeed, 0.0, 0.0));
      p.angularVelocity.push_back(Vec3::Zero());
    }
    DemEngine sys(s, std::move(p));
    const double sCrit =
        ruptureDistance(r, volume, setup.contactAngle);  // Eq. 12 (equal spheres)
    auto row = [&]() {
      const Particles& q = sys.particles();
      const std::size_t mover = q.id[0] == 1 ? 0 : 1;
      CapillaryValidationRow out;
      out.bridgeVolume = volume;
      out.time = sys.time();
      out.gap = (q.position[mover] - q.position[1 - mover]).norm() - 2.0 * r;
      out.force = -q.force[mover].x();
      out.bridgeIntact = sys.bridgeCount() > 0;
      return out;
    };
    rows.push_back(row());
    const double endGap = setup.endGapFactor * sCrit;
    const auto total = std::int64_t(std::ceil(endGap / (setup.separationSpeed * setup.timeStep)));
    for (std::int64_t k = 1; k <= total; ++k) {
      sys.step();
      if (k % setup.rowInterval == 0 || k == total) rows.push_back(row());
    }
  }
  return rows;
}

}  // namespace wetgran::dem
