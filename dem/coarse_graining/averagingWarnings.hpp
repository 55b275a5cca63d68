#pragma once
// What the averaging cannot resolve, said in words (issue 10, items 3 and 4): rows whose
// shear band is narrower than the cells can resolve (bandResolution), and cells whose
// solid fraction exceeds the densest packing of spheres, which no packing reaches and
// which in small centre_in_volume cells is the counting noise of whole particles. The
// lines go to the run log, to the coarse-grain command's output, to /metadata of the
// fields file (averagingWarnings) and from there to wetgran-fit's warnings.
#include <string>
#include <vector>

#include "dem/coarse_graining/fields.hpp"

namespace wetgran::dem::cg {

// pi / (3 sqrt 2), the densest packing of equal spheres (Kepler's conjecture, Hales 2005).
inline constexpr double densestPacking = 0.74048048969306104;

// One line per finding, none when the fields show neither.
std::vector<std::string> averagingWarnings(const Fields& fields, const CoarseGrainingParameters& averaging);

}  // namespace wetgran::dem::cg
