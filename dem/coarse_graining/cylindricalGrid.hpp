#pragma once
// The coordinate system of the micro-macro transition (paper 4.1): an (r, z) grid of
// torus-shaped averaging volumes, averaged over phi. In a periodic sector of angle
// Theta a cell spans Theta in phi, so its volume is Theta * r_c * dr * dz (exact for an
// annulus: Theta/2 (r_hi^2 - r_lo^2) dz = Theta r_c dr dz).
#include <cstddef>
#include <optional>

#include "dem/config/parameters.hpp"

namespace wetgran::dem::cg {

class CylindricalGrid {
 public:
  // nr x nz cells of size dr x dz starting at (rMin, zMin); sectorAngle in radians.
  CylindricalGrid(double rMin, double dr, std::size_t nr, double zMin, double dz,
                  std::size_t nz, double sectorAngle);

  // The grid of a run: r from r_i to r_o, z from the bottom (z = 0) to
  // gridHeightFactor * fill height, with the configured cell sizes rounded so that
  // a whole number of cells fits (cells never straddle a wall). Throws
  // std::invalid_argument naming the [averaging] key for impossible sizes.
  static CylindricalGrid fromConfig(const RunConfig& config);

  std::size_t radialCount() const { return nr_; }
  std::size_t verticalCount() const { return nz_; }
  std::size_t size() const { return nr_ * nz_; }
  double radialSize() const { return dr_; }
  double verticalSize() const { return dz_; }
  double rMin() const { return rMin_; }
  double zMin() const { return zMin_; }
  double rMax() const { return rMin_ + dr_ * static_cast<double>(nr_); }
  double zMax() const { return zMin_ + dz_ * static_cast<double>(nz_); }
  double sectorAngle() const { return sectorAngle_; }

  // Flat index of cell (ir, iz): r runs fastest (the /cells table order).
  std::size_t index(std::size_t ir, std::size_t iz) const { return iz * nr_ + ir; }
  std::size_t radialIndex(std::size_t cell) const { return cell % nr_; }
  std::size_t verticalIndex(std::size_t cell) const { return cell / nr_; }
  double centreR(std::size_t ir) const { return rMin_ + (static_cast<double>(ir) + 0.5) * dr_; }
  double centreZ(std::size_t iz) const { return zMin_ + (static_cast<double>(iz) + 0.5) * dz_; }
  double cellVolume(std::size_t cell) const;

  bool contains(double r, double z) const;
  // The cell whose volume holds (r, z), if any ("i in Delta V" of Eq. 13-15).
  std::optional<std::size_t> locate(double r, double z) const;

 private:
  double rMin_, dr_;
  std::size_t nr_;
  double zMin_, dz_;
  std::size_t nz_;
  double sectorAngle_;
};

// How far above the fill height the grid reaches (dem/config/parameters.hpp, where the
// configuration rules read it too).
inline constexpr double gridHeightFactor = averagingGridHeightFactor;

}  // namespace wetgran::dem::cg
