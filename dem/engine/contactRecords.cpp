#include "dem/engine/contactRecords.hpp"

#include <Eigen/Geometry>  // cross products

#include "dem/interaction/normalSpringDashpot.hpp"
#include "dem/interaction/ruptureDistance.hpp"
#include "dem/interaction/tangentialForce.hpp"

namespace wetgran::dem {

namespace {

// Eq. 8-10 of a touching pair, i's frame; j's velocities already seen through its image.
// The record gives this force in i's frame and j's branch vector in j's own frame; across
// the seam coarse graining rotates -f into j's frame for j's half (cellSums.cpp).
Vec3 mechanicalForce(const PairLaw& law, const Vec3& n, double delta, double ai, double aj,
                     const Vec3& vi, const Vec3& wi, const Vec3& vj, const Vec3& wj, const Vec3& chi) {
  const Vec3 vr = vi - vj - (ai * wi + aj * wj).cross(n);
  const double vn = vr.dot(n);
  const Vec3 vt = vr - vn * n;
  const double fn = normalSpringDashpotForce(law.kn, law.gn, delta, vn);  // Eq. 8
  Vec3 ft(tangentialSpringDashpot(law.kt, chi.x(), law.gt, vt.x()),     // Eq. 9
          tangentialSpringDashpot(law.kt, chi.y(), law.gt, vt.y()),
          tangentialSpringDashpot(law.kt, chi.z(), law.gt, vt.z()));
  ft *= coulombScale(ft.x() * ft.x() + ft.y() * ft.y() + ft.z() * ft.z(), coulombLimit(law.mu, fn));
  return fn * n + ft;
}

}  // namespace

std::vector<ContactRecord> contactRecords(const Particles& p, const NeighbourList& list,
                                          const PairHistoryArrays& histories,
                                          const ImageTable& images, const PairLaw& law) {
  std::vector<ContactRecord> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::uint32_t i = list.first[k], j = list.second[k];
    const int c = list.image[k];
    const Vec3 d = p.position[i] - images.position(p.position[j], c);
    const double r = d.norm();
    const Vec3 n = d / r;
    const double delta = p.radius[i] + p.radius[j] - r;
    const bool bridge = law.capillary != CapillaryLaw::none && histories.bridge[k] != 0;
    if (!(delta > 0.0) && !bridge) continue;
    const double ai = p.radius[i] - 0.5 * delta, aj = p.radius[j] - 0.5 * delta;
    ContactRecord rec;
    rec.i = i;
    rec.j = j;
    rec.overlap = delta;
    rec.bridge = bridge;
    Vec3 f = Vec3::Zero();
    if (delta > 0.0)
      f = mechanicalForce(law, n, delta, ai, aj, p.velocity[i], p.angularVelocity[i],
                          images.vector(p.velocity[j], c), images.vector(p.angularVelocity[j], c),
                          histories.tangential[k]);
    Vec3 fc = Vec3::Zero();
    if (bridge) fc = -capillaryForce(law, -delta, bridgeRadius(p.radius[i], p.radius[j])) * n;
    rec.force = f + fc;
    rec.capillaryForce = fc;
    rec.branchI = -ai * n;
    rec.branchJ = images.vectorInverse(Vec3(aj * n), c);
    out.push_back(rec);
  }
  return out;
}

std::size_t touchingPairCount(const Particles& p, const NeighbourList& list, const ImageTable& images) {
  std::size_t c = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::uint32_t i = list.first[k], j = list.second[k];
    const Vec3 d = p.position[i] - images.position(p.position[j], list.image[k]);
    const double r = p.radius[i] + p.radius[j];
    if (d.squaredNorm() < r * r) ++c;
  }
  return c;
}

}  // namespace wetgran::dem
