#pragma once
// Periodic boundaries of the simulated domain:
//  - none;
//  - cartesianX: period `length` along x, home cell origin <= x < origin + length
//    (the straight slab of the LIGGGHTS peer);
//  - rotationalZ: an angular sector 0 <= phi < angle about the z axis, the faces at
//    phi = 0 and phi = angle identified by a rotation through `angle` (the quarter ring
//    of Luding's split-bottom runs). Vectors (velocities, angular velocities, spring
//    histories) crossing the seam are rotated with the positions.
//
// An image is one of three transforms, coded 0 (identity), 1 (+one period: x + L or a
// rotation by +angle) and 2 (-one period). Pairs across the seam store the code of the
// image of their second particle (dem/neighbour/neighbourList.hpp).
#include <cstdint>

#include "dem/core/vector.hpp"

namespace wetgran::dem {

enum class PeriodicKind : std::uint8_t { none = 0, cartesianX = 1, rotationalZ = 2 };

struct PeriodicBoundary {
  PeriodicKind kind = PeriodicKind::none;
  double length = 0.0;  // cartesianX: period [m]
  double origin = 0.0;  // cartesianX: lower end of the home cell [m]
  double angle = 0.0;   // rotationalZ: sector angle [rad], 0 < angle < 2 pi
};

// The three image transforms as rotation (cos, sin about z) plus shift along x.
struct ImageTable {
  double cosA[3] = {1.0, 1.0, 1.0};
  double sinA[3] = {0.0, 0.0, 0.0};
  double shiftX[3] = {0.0, 0.0, 0.0};

  explicit ImageTable(const PeriodicBoundary& pb);
  ImageTable() = default;

  Vec3 position(const Vec3& x, int code) const {
    return Vec3(cosA[code] * x.x() - sinA[code] * x.y() + shiftX[code],
                sinA[code] * x.x() + cosA[code] * x.y(), x.z());
  }
  Vec3 vector(const Vec3& v, int code) const {  // velocities, spins, springs
    return Vec3(cosA[code] * v.x() - sinA[code] * v.y(), sinA[code] * v.x() + cosA[code] * v.y(),
                v.z());
  }
  Vec3 vectorInverse(const Vec3& v, int code) const {
    return Vec3(cosA[code] * v.x() + sinA[code] * v.y(), -sinA[code] * v.x() + cosA[code] * v.y(),
                v.z());
  }
};

inline int inverseImage(int code) { return code == 0 ? 0 : 3 - code; }

// Which image brings a point back into the home cell (0 if it is inside); at most one
// period is corrected, enough since particles are wrapped at every list rebuild.
int homeImage(const PeriodicBoundary& pb, const Vec3& x);

// Distance of a point of the home cell from the lower (face 0) and upper (face 1) seam.
double distanceToSeam(const PeriodicBoundary& pb, const Vec3& x, int face);

}  // namespace wetgran::dem
