#include "dem/coarse_graining/cylindricalGrid.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace wetgran::dem::cg {

namespace {
constexpr double pi = 3.14159265358979323846;

[[noreturn]] void badKey(const std::string& key, double value, const std::string& expected) {
  std::ostringstream msg;
  msg << "coarse graining: " << key << " = " << value << " is not allowed (" << expected << ")";
  throw std::invalid_argument(msg.str());
}
}  // namespace

CylindricalGrid::CylindricalGrid(double rMin, double dr, std::size_t nr, double zMin, double dz,
                                 std::size_t nz, double sectorAngle)
    : rMin_(rMin), dr_(dr), nr_(nr), zMin_(zMin), dz_(dz), nz_(nz), sectorAngle_(sectorAngle) {
  if (!(dr > 0.0) || !(dz > 0.0) || nr == 0 || nz == 0)
    throw std::invalid_argument("coarse graining: the (r, z) grid needs positive cell sizes and at least one cell");
  if (!(rMin >= 0.0)) throw std::invalid_argument("coarse graining: the grid must start at r >= 0");
  if (!(sectorAngle > 0.0) || sectorAngle > 2.0 * pi * (1.0 + 1e-12))
    throw std::invalid_argument("coarse graining: the sector angle must lie in (0, 360] degrees");
}

CylindricalGrid CylindricalGrid::fromConfig(const RunConfig& config) {
  const CellGeometry& cell = config.cell;
  const CoarseGrainingParameters& avg = config.averaging;
  const double gap = cell.outerRadius - cell.innerRadius;
  // Messages name the TOML keys (dem/config/configKeys.cpp) in their units.
  constexpr double mm = 1e3;
  if (!(gap > 0.0)) badKey("cell.outer_radius_mm", cell.outerRadius * mm, "must exceed cell.inner_radius_mm");
  if (!(cell.fillHeight > 0.0)) badKey("cell.fill_height_mm", cell.fillHeight * mm, "must be > 0");
  if (!(avg.radialCellSize > 0.0) || avg.radialCellSize > gap)
    badKey("averaging.radial_cell_size_mm", avg.radialCellSize * mm, "must lie in (0, r_o - r_i]");
  const double height = gridHeightFactor * cell.fillHeight;
  if (!(avg.verticalCellSize > 0.0) || avg.verticalCellSize > height)
    badKey("averaging.vertical_cell_size_mm", avg.verticalCellSize * mm, "must lie in (0, 1.25 x cell.fill_height_mm]");
  if (!(cell.sectorAngle.degrees() > 0.0) || cell.sectorAngle.degrees() > 360.0)
    badKey("cell.sector_angle_deg", cell.sectorAngle.degrees(), "must lie in (0, 360]");
  // Round to whole cells: the radial size so that cells end exactly at both walls.
  const auto nr = static_cast<std::size_t>(std::max(1.0, std::round(gap / avg.radialCellSize)));
  const auto nz = static_cast<std::size_t>(std::max(1.0, std::ceil(height / avg.verticalCellSize - 1e-9)));
  return CylindricalGrid(cell.innerRadius, gap / static_cast<double>(nr), nr, 0.0,
                         avg.verticalCellSize, nz, cell.sectorAngle.radians());
}

double CylindricalGrid::cellVolume(std::size_t cell) const {
  return sectorAngle_ * centreR(radialIndex(cell)) * dr_ * dz_;
}

bool CylindricalGrid::contains(double r, double z) const {
  return r >= rMin_ && r < rMax() && z >= zMin_ && z < zMax();
}

std::optional<std::size_t> CylindricalGrid::locate(double r, double z) const {
  if (!contains(r, z)) return std::nullopt;
  auto ir = static_cast<std::size_t>((r - rMin_) / dr_);
  auto iz = static_cast<std::size_t>((z - zMin_) / dz_);
  // Guard the upper edge against round-off in the division.
  if (ir >= nr_) ir = nr_ - 1;
  if (iz >= nz_) iz = nz_ - 1;
  return index(ir, iz);
}

}  // namespace wetgran::dem::cg
