#pragma once
// Strain rate magnitude of the azimuthal flow (Eq. 16):
//   gammadot = 1/2 sqrt((du_phi/dr - u_phi/r)^2 + (du_phi/dz)^2).
// With omega = u_phi / r the bracket terms are r domega/dr and r domega/dz (an
// identity), which is how we evaluate them: a rigid rotation then gives exactly zero
// whatever the positions of the particles inside a cell, and omega is the field the
// shear-band fit (Eq. 21) uses anyway.
#include <vector>

#include "dem/coarse_graining/cylindricalGrid.hpp"

namespace wetgran::dem::cg {

// omega per cell [rad/s] and which cells hold a usable value. Derivatives are
// second-order finite differences: central where both neighbours are usable,
// one-sided three-point at the grid's edges and next to unusable cells, first-order
// two-point where only one neighbour is usable. Cells that are unusable themselves,
// or have no usable neighbour in r or in z, get NaN.
std::vector<double> strainRate(const CylindricalGrid& grid, const std::vector<double>& omega,
                               const std::vector<bool>& usable);

}  // namespace wetgran::dem::cg
