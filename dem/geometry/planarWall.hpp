#pragma once
// A flat wall acting on particles with the same normal and tangential law as a
// particle pair (Eq. 8-10), as a body of infinite mass and radius: the plane
// normal.x = offset with `normal` pointing into the domain, its surface moving with
// `velocity` (tangential: a shearing wall). No capillary bridge to walls (the cell's
// rough walls are glued particles, which do carry bridges). History per
// (particle id, wall) survives list rebuilds like the pair histories.
#include <Eigen/Geometry>  // cross products

#include "dem/core/vector.hpp"

namespace wetgran::dem {

struct PlanarWall {
  Vec3 normal = Vec3::UnitZ();
  double offset = 0.0;
  Vec3 velocity = Vec3::Zero();
};

}  // namespace wetgran::dem
