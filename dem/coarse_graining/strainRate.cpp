#include "dem/coarse_graining/strainRate.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace wetgran::dem::cg {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// d(value)/dx at position k of a line of n cells, spacing h; at(k) and ok(k) read the line.
template <class At, class Ok>
double derivative(std::size_t k, std::size_t n, double h, At at, Ok ok) {
  const bool left1 = k >= 1 && ok(k - 1), left2 = k >= 2 && left1 && ok(k - 2);
  const bool right1 = k + 1 < n && ok(k + 1), right2 = k + 2 < n && right1 && ok(k + 2);
  if (left1 && right1) return (at(k + 1) - at(k - 1)) / (2.0 * h);
  if (right2) return (-3.0 * at(k) + 4.0 * at(k + 1) - at(k + 2)) / (2.0 * h);
  if (left2) return (3.0 * at(k) - 4.0 * at(k - 1) + at(k - 2)) / (2.0 * h);
  if (right1) return (at(k + 1) - at(k)) / h;
  if (left1) return (at(k) - at(k - 1)) / h;
  return nan;
}
}  // namespace

std::vector<double> strainRate(const CylindricalGrid& grid, const std::vector<double>& omega,
                               const std::vector<bool>& usable) {
  if (omega.size() != grid.size() || usable.size() != grid.size())
    throw std::invalid_argument("coarse graining: strain rate needs one omega per cell");
  const std::size_t nr = grid.radialCount(), nz = grid.verticalCount();
  std::vector<double> result(grid.size(), nan);
  for (std::size_t iz = 0; iz < nz; ++iz)
    for (std::size_t ir = 0; ir < nr; ++ir) {
      const std::size_t c = grid.index(ir, iz);
      if (!usable[c]) continue;
      const double dOmegaDr = derivative(
          ir, nr, grid.radialSize(), [&](std::size_t k) { return omega[grid.index(k, iz)]; },
          [&](std::size_t k) { return bool(usable[grid.index(k, iz)]); });
      const double dOmegaDz = derivative(
          iz, nz, grid.verticalSize(), [&](std::size_t k) { return omega[grid.index(ir, k)]; },
          [&](std::size_t k) { return bool(usable[grid.index(ir, k)]); });
      const double r = grid.centreR(ir);
      // Eq. 16: du_phi/dr - u_phi/r = r domega/dr, du_phi/dz = r domega/dz.
      result[c] = 0.5 * r * std::hypot(dOmegaDr, dOmegaDz);
    }
  return result;
}

}  // namespace wetgran::dem::cg
