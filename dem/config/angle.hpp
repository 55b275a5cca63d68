#pragma once
// An angle that a configuration file gives in degrees, converted to radians once, where
// the file is read (dem/config/configKeys.cpp); the engine, the geometry and coarse
// graining use radians() only. The degrees are kept as written, so that the resolved
// text (RUN/config.toml, the `config` metadata of every output) reads back to the same
// value and messages show the user's number.
#include <cmath>

namespace wetgran::dem {

class Angle {
 public:
  // 360 degrees gives exactly 2 pi (360 * pi / 180 rounds to 2 pi), the full ring.
  static constexpr Angle fromDegrees(double degrees) {
    return Angle(degrees, degrees * M_PI / 180.0);
  }
  constexpr double radians() const { return radians_; }
  constexpr double degrees() const { return degrees_; }

 private:
  constexpr Angle(double degrees, double radians) : degrees_(degrees), radians_(radians) {}
  double degrees_;
  double radians_;
};

}  // namespace wetgran::dem
