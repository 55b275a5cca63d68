#pragma once
// Time-averaged fields of one constructed snapshot: particles of a quarter ring turning
// at omega(r) = 0.06 (r - 0.02) / 0.04 rad/s, every third pair in contact, so that every
// field is non-trivial and the empty cells near the top carry flags. For the tests of
// the fields file and of the file contract with the rheology stage.
#include "dem/coarse_graining/fields.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "tests/coarse_graining/constructedParticles.hpp"

namespace wetgran::dem::cg::test {

inline Fields shearedRingFields(const RunConfig& config, unsigned seed) {
  TimeAverage average(config);
  Snapshot s = randomRotatingParticles(
      config, 2000, 0.014, [](double r, double) { return 0.06 * (r - 0.02) / 0.04; }, seed);
  for (std::uint32_t k = 0; k + 1 < 2000; k += 3)
    addContact(s, k, k + 1, Vec3(-1e-3, 3e-4, 2e-4), Vec3(0, 0, 1e-4));
  average.add(s);
  return average.evaluate();
}

}  // namespace wetgran::dem::cg::test
