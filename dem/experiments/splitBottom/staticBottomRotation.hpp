#pragma once
// Does the material over the static bottom stay at rest? In a split-bottom cell (paper
// Fig. 6, section 3.5) the bottom r < r_s holds the material near it at rest, and the
// shear band (Eq. 21) rises from the split r_s; if the rough bottom does not grip, the
// packing slides over it as a block and turns with the outer wall: no band, and the
// cells hold no split-bottom flow (issue 10, item 3). The test: the mass-weighted mean
// angular velocity omega / Omega of the material in a region over the static bottom,
// 2 d_P clear of the inner wall and of the split (the band is only a few d_P wide near
// the bottom, Fenistein & van Hecke 2003, so its tail adds little), from the top of the
// wall layer (averaging.wall_exclusion_mm) up 4 d_P. A band puts it near 0, the failure near 1;
// half-way between is the threshold. The run checks it from the particles while shearing
// (staticBottomRotation), the coarse graining from the averaged cells (shearBandVerdict).
#include <cstddef>
#include <string>

#include "dem/config/parameters.hpp"
#include "dem/core/particles.hpp"

namespace wetgran::dem {

// omega / Omega above this: the material over the static bottom turns with the outer wall.
inline constexpr double staticBottomRotationThreshold = 0.5;
// The run checks only after this much shear [s]: the packing takes a moment to respond
// to the start of the walls (at the paper's 0.01 Hz, 0.5 s turns the wall by 1.8 deg).
inline constexpr double staticBottomCheckStart = 0.5;

// r_i + 2 d_P < r < r_s - 2 d_P, z_w <= z <= z_w + 4 d_P with z_w = averaging.wallExclusion.
struct StaticBottomRegion {
  double rMin = 0.0, rMax = 0.0, zMin = 0.0, zMax = 0.0;  // [m]
  bool empty() const { return !(rMax > rMin) || !(zMax > zMin); }
  bool contains(double r, double z) const { return r > rMin && r < rMax && z >= zMin && z <= zMax; }
};
StaticBottomRegion staticBottomRegion(const RunConfig& config);
// "18.7 mm < r < 41 mm, 4 mm <= z <= 12 mm", for messages.
std::string describe(const StaticBottomRegion& region);

struct StaticBottomRotation {
  double omegaRatio = 0.0;  // mass-weighted mean omega / Omega of the free particles in the region
  std::size_t particles = 0;  // free particles in the region (0: omegaRatio means nothing)
  bool turnsWithWall() const { return particles > 0 && omegaRatio > staticBottomRotationThreshold; }
};

// From the free particles' centres and velocities (omega = (x v_y - y v_x) / r^2 about z);
// reads only. Omega > 0: the angular velocity of the rotating walls.
StaticBottomRotation staticBottomRotation(const Particles& particles, const StaticBottomRegion& region,
                                          double Omega);

}  // namespace wetgran::dem
