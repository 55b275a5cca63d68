#include "dem/engine/listFrame.hpp"

#include <algorithm>
#include <cmath>

namespace wetgran::dem {

ListFrame chooseListFrame(const WallMotion& motion, const Particles& p,
                          const std::vector<PlanarWall>& walls) {
  ListFrame f;
  // Largest distance from the axis (rotation) or any presence (translation) of the
  // kinematic particles at rest and of those that move with the wall.
  double atRest = -1.0, moving = -1.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.mobility[i] == Mobility::free) continue;
    const double r = std::hypot(p.position[i].x(), p.position[i].y()) + p.radius[i];
    if (rotatesWithOuterWall(p.mobility[i])) moving = std::max(moving, r);
    else atRest = std::max(atRest, r);
  }
  if (moving < 0.0) return f;  // nothing moves with the wall: the lab frame
  if (motion.kind == WallMotion::Kind::rotationAboutZ) {
    if (motion.angularVelocity == 0.0) return f;
    for (const PlanarWall& w : walls)
      if (w.normal.x() != 0.0 || w.normal.y() != 0.0) return f;
    // Rounded to 1/1024: the radii come from positions that the rotation by Omega dt per
    // step changes in their last bits, and a resumed run chooses its frame from the
    // positions at the resume. Unrounded, the two frames would differ by rounding, which
    // can move a rebuild by a step and so change the trajectory's bits; rounded, they are
    // the same (and any frame is valid).
    const double share = atRest < 0.0 ? 1.0 : std::round(1024.0 * moving / (atRest + moving)) / 1024.0;
    f.kind = ListFrame::Kind::rotationAboutZ;
    f.angularVelocity = share * motion.angularVelocity;
  } else {
    if (motion.velocity.isZero(0.0)) return f;
    const Vec3 v = (atRest < 0.0 ? 1.0 : 0.5) * motion.velocity;
    for (const PlanarWall& w : walls)
      if (w.normal.dot(v) != 0.0) return f;
    f.kind = ListFrame::Kind::translation;
    f.velocity = v;
  }
  return f;
}

}  // namespace wetgran::dem
