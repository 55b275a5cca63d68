#include "dem/geometry/periodicBoundary.hpp"

#include <cmath>
#include <limits>

namespace wetgran::dem {

ImageTable::ImageTable(const PeriodicBoundary& pb) {
  if (pb.kind == PeriodicKind::cartesianX) {
    shiftX[1] = pb.length;
    shiftX[2] = -pb.length;
  } else if (pb.kind == PeriodicKind::rotationalZ) {
    cosA[1] = cosA[2] = std::cos(pb.angle);
    sinA[1] = std::sin(pb.angle);
    sinA[2] = -sinA[1];
  }
}

int homeImage(const PeriodicBoundary& pb, const Vec3& x) {
  switch (pb.kind) {
    case PeriodicKind::cartesianX:
      if (x.x() < pb.origin) return 1;
      if (x.x() >= pb.origin + pb.length) return 2;
      return 0;
    case PeriodicKind::rotationalZ: {
      const double phi = std::atan2(x.y(), x.x());  // (-pi, pi]
      // Points just below phi = 0 come back with +angle; points at or beyond the upper
      // face with -angle. Half the complement decides which face a point is nearer.
      const double mid = 0.5 * (pb.angle - 2.0 * M_PI);  // negative
      double p = phi;
      if (p < mid) p += 2.0 * M_PI;
      if (p < 0.0) return 1;
      if (p >= pb.angle) return 2;
      return 0;
    }
    default:
      return 0;
  }
}

double distanceToSeam(const PeriodicBoundary& pb, const Vec3& x, int face) {
  switch (pb.kind) {
    case PeriodicKind::cartesianX:
      return face == 0 ? x.x() - pb.origin : pb.origin + pb.length - x.x();
    case PeriodicKind::rotationalZ: {
      // Distance to the half-plane phi = 0 (face 0) or phi = angle (face 1).
      const double ca = face == 0 ? 1.0 : std::cos(pb.angle);
      const double sa = face == 0 ? 0.0 : std::sin(pb.angle);
      const double along = ca * x.x() + sa * x.y();   // along the face direction
      const double across = -sa * x.x() + ca * x.y();  // normal to the face
      if (along <= 0.0) return std::hypot(x.x(), x.y());  // behind the axis
      return std::abs(across);
    }
    default:
      return std::numeric_limits<double>::infinity();
  }
}

}  // namespace wetgran::dem
