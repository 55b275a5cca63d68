#pragma once
// The frame in which the engine asks whether its neighbour list is still valid.
//
// The Verlet test (rebuild when some particle has moved more than skin/2 since the last
// rebuild) holds in any frame that moves rigidly: a common rotation about z or a common
// translation changes no distance between two particles, and it commutes with the
// periodic images (rotations about z, shifts along x). In the lab frame the wall
// particles of a split-bottom cell travel Omega r_o per unit time and trigger a
// rebuild every ~200 steps at 0.1 Hz, although the packing near them moves with them.
// In a frame turning at Omega_F the static wall particles travel Omega_F r_s and the
// rotating ones (Omega - Omega_F) r_r; Omega_F = Omega r_r / (r_s + r_r) makes the two
// equal, which halves (or better) the largest displacement of the walls and of the
// packing beside them, and so the number of rebuilds. The same for a translating wall
// (the peer slab): a frame moving at U/2. docs/dem-engine.md, "When the list is rebuilt".
//
// The frame's state is the number of steps since the last rebuild (DemListState), so
// that a resumed run makes the same decisions bit for bit.
#include <cmath>
#include <cstdint>
#include <vector>

#include "dem/core/particles.hpp"
#include "dem/geometry/planarWall.hpp"
#include "dem/integration/velocityVerlet.hpp"

namespace wetgran::dem {

// The frame's rigid motion since the last rebuild, applied to a reference position.
struct FrameMotion {
  bool moves = false;
  double cosA = 1.0, sinA = 0.0;  // rotation about z
  Vec3 shift = Vec3::Zero();
  Vec3 apply(const Vec3& x) const {
    return Vec3(cosA * x.x() - sinA * x.y() + shift.x(), sinA * x.x() + cosA * x.y() + shift.y(),
                x.z() + shift.z());
  }
};

struct ListFrame {
  enum class Kind { lab, rotationAboutZ, translation } kind = Kind::lab;
  double angularVelocity = 0.0;  // Omega_F [rad/s]
  Vec3 velocity = Vec3::Zero();  // V_F [m/s]

  // Where the frame has taken a point of the rebuild after `steps` steps of dt.
  FrameMotion after(std::int64_t steps, double dt) const {
    FrameMotion m;
    const double t = double(steps) * dt;
    if (kind == Kind::rotationAboutZ) {
      m.moves = true;
      m.cosA = std::cos(angularVelocity * t);
      m.sinA = std::sin(angularVelocity * t);
    } else if (kind == Kind::translation) {
      m.moves = true;
      m.shift = t * velocity;
    }
    return m;
  }
};

// The frame for the wall motion `motion` of the kinematic particles of `p`: the lab
// frame where nothing moves, where the frame would move a planar wall (a rotation about
// z moves any wall whose normal is not along z, a translation one whose normal it
// does not lie in), or where the particles have no kinematic ones at all.
ListFrame chooseListFrame(const WallMotion& motion, const Particles& p,
                          const std::vector<PlanarWall>& walls);

}  // namespace wetgran::dem
