#include "dem/engine/wallContacts.hpp"

#include <Eigen/Geometry>  // cross products

#include "dem/interaction/normalSpringDashpot.hpp"
#include "dem/interaction/tangentialForce.hpp"

namespace wetgran::dem {

WallContactList findWallContacts(const Particles& p, const std::vector<Vec3>& reference,
                                 const std::vector<PlanarWall>& walls, double skin) {
  WallContactList list;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.mobility[i] != Mobility::free) continue;
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const double d = walls[w].normal.dot(reference[i]) - walls[w].offset;
      if (d < p.radius[i] + skin) {
        list.particle.push_back(std::uint32_t(i));
        list.wall.push_back(std::uint16_t(w));
      }
    }
  }
  return list;
}

void addWallForce(Particles& p, WallContactList& contacts, std::size_t k,
                  const std::vector<PlanarWall>& walls, const ContactParameters& c, double dt) {
  const std::size_t i = contacts.particle[k];
  const PlanarWall& wall = walls[contacts.wall[k]];
  const Vec3& n = wall.normal;
  const double d = n.dot(p.position[i]) - wall.offset;
  const double delta = p.radius[i] - d;
  if (!(delta > 0.0)) {
    contacts.tangential[k].setZero();
    return;
  }
  const double a = p.radius[i] - delta;  // contact point on the plane
  const Vec3 vr = p.velocity[i] - wall.velocity - a * p.angularVelocity[i].cross(n);
  const double vn = vr.dot(n);
  const Vec3 vt = vr - vn * n;
  const double fn = normalSpringDashpotForce(c.normal.stiffness, c.normal.damping, delta, vn);
  Vec3& chi = contacts.tangential[k];
  Vec3 ft;
  tangentialSpringForce<SpringOnLimit::divide>(
      chi.x(), chi.y(), chi.z(), ft.x(), ft.y(), ft.z(), n.x(), n.y(), n.z(), vt.x(), vt.y(),
      vt.z(), dt, fn, c.tangential.stiffness, 0.0, c.tangential.damping, c.tangential.friction);
  p.force[i] += fn * n + ft;
  p.torque[i] += (-a * n).cross(ft);
}

}  // namespace wetgran::dem
