#include "dem/experiments/splitBottom/splitBottomCell.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "dem/experiments/splitBottom/roughBottom.hpp"
#include "dem/geometry/particleRadius.hpp"

namespace wetgran::dem {

double sectorAngle(const CellGeometry& cell) { return cell.sectorAngle.radians(); }

void appendParticle(Particles& out, std::uint64_t id, Mobility mobility, double radius,
                    double density, const Vec3& position) {
  const double m = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  out.id.push_back(id);
  out.mobility.push_back(mobility);
  out.radius.push_back(radius);
  out.mass.push_back(m);
  out.inertia.push_back(0.4 * m * radius * radius);
  out.position.push_back(position);
  out.velocity.push_back(Vec3::Zero());
  out.angularVelocity.push_back(Vec3::Zero());
  out.force.push_back(Vec3::Zero());
  out.torque.push_back(Vec3::Zero());
}

void addWallRing(double rho, double z, double alpha, const MaterialParameters& mat, bool shifted,
                 Mobility mob, Particles& out, std::uint64_t& nextId) {
  const double d = mat.diameter;
  const int n = std::max(1, int(std::floor(alpha * rho / d)));
  const double step = alpha / n;
  for (int k = 0; k < n; ++k) {
    const double phi = (k + (shifted ? 0.5 : 0.0)) * step;
    appendParticle(out, nextId++, mob, 0.5 * d, mat.density,
                   Vec3(rho * std::cos(phi), rho * std::sin(phi), z));
  }
}

void addRoughWalls(const CellGeometry& cell, const MaterialParameters& mat, double wallHeight,
                   std::uint64_t seed, Particles& out, std::uint64_t& nextId) {
  const double alpha = sectorAngle(cell);
  const double row = 0.5 * std::sqrt(3.0) * mat.diameter;  // hexagonal row spacing
  // Bottom, z = 0 (roughBottom.hpp): static inside the split radius.
  addRoughBottom(cell, mat, seed, out, nextId);
  // Cylinders: rings stacked from z = row up to the wall height.
  int k = 0;
  for (double z = row; z <= wallHeight; z += row, ++k) {
    addWallRing(cell.innerRadius, z, alpha, mat, k % 2 == 1, Mobility::staticWall, out, nextId);
    addWallRing(cell.outerRadius, z, alpha, mat, k % 2 == 1, Mobility::rotatingWall, out, nextId);
  }
}

std::size_t fillParticleCount(const CellGeometry& cell, const MaterialParameters& mat,
                              double packing) {
  const double r = 0.5 * mat.diameter;
  const double ri = cell.innerRadius + r, ro = cell.outerRadius - r;
  const double volume = 0.5 * sectorAngle(cell) * (ro * ro - ri * ri) * cell.fillHeight;
  const double vp = 4.0 / 3.0 * M_PI * meanCubedRadius(mat);
  return std::size_t(std::llround(packing * volume / vp));
}

double addFillParticles(const CellGeometry& cell, const MaterialParameters& mat,
                        const ProtocolParameters& protocol, std::size_t count, Particles& out,
                        std::uint64_t& nextId) {
  std::mt19937_64 rng(protocol.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const std::vector<double> radii = drawRadii(mat, count, rng);
  const double rMax = count ? *std::max_element(radii.begin(), radii.end()) : 0.5 * mat.diameter;
  const double alpha = sectorAngle(cell);
  const bool full = alpha >= 2.0 * M_PI - 1e-12;
  // Keep one wall particle's diameter (plus the largest radius) from every wall.
  const double gapWall = 0.5 * mat.diameter + rMax + 0.05 * rMax;
  const double rhoLo = cell.innerRadius + gapWall, rhoHi = cell.outerRadius - gapWall;
  const double zLo = 0.5 * mat.diameter + rMax + 0.05 * rMax;
  // rhoHi > rhoLo: a rule of the configuration (dem/config/configRules.cpp).
  double zTop = zLo;
  const double jitter = 0.04 * rMax;
  if (protocol.fill == FillMethod::lattice) {
    // A cubic lattice in (rho, rho*phi, z) with spacing 2.1 R_max, filled from the bottom.
    const double a = 2.1 * rMax;
    std::size_t placed = 0;
    for (double z = zLo; placed < count; z += a) {
      for (double rho = rhoLo; rho <= rhoHi && placed < count; rho += a) {
        const double span = full ? alpha * rho : alpha * rho - a;  // keep the seam clear
        const int n = std::max(0, int(std::floor(span / a)));
        for (int m = 0; m < n && placed < count; ++m) {
          const double phi = (full ? (m + 0.5) * a : (m + 1.0) * a) / rho;
          const Vec3 x(rho * std::cos(phi) + jitter * (2 * uni(rng) - 1),
                       rho * std::sin(phi) + jitter * (2 * uni(rng) - 1), z + jitter * (2 * uni(rng) - 1));
          appendParticle(out, nextId++, Mobility::free, radii[placed], mat.density, x);
          zTop = std::max(zTop, x.z());
          ++placed;
        }
      }
      if (z > 1000.0 * (cell.fillHeight + 1.0))
        throw std::invalid_argument("cell: cannot place the fill particles (sector too narrow?)");
    }
  } else {
    // Random sequential insertion at about 30 % packing in a column tall enough.
    const double area = 0.5 * alpha * (rhoHi * rhoHi - rhoLo * rhoLo);
    double volume = 0.0;
    for (double r : radii) volume += 4.0 / 3.0 * M_PI * r * r * r;
    const double height = volume / (0.3 * area) + 2.0 * rMax;
    const double cellSize = 2.0 * rMax;
    std::unordered_map<std::int64_t, std::vector<std::uint32_t>> grid;
    auto key = [&](int ix, int iy, int iz) {
      return (std::int64_t(ix + 100000) * 200000 + (iy + 100000)) * 200000 + iz;
    };
    const std::size_t first = out.size();
    for (std::size_t placed = 0; placed < count; ++placed) {
      const double r = radii[placed];
      for (int attempt = 0;; ++attempt) {
        if (attempt > 100000)
          throw std::invalid_argument("cell: random insertion failed (too many particles?)");
        const double rho = std::sqrt(rhoLo * rhoLo + uni(rng) * (rhoHi * rhoHi - rhoLo * rhoLo));
        const double margin = full ? 0.0 : rMax / rho;
        const double phi = margin + uni(rng) * (alpha - 2.0 * margin);
        const Vec3 x(rho * std::cos(phi), rho * std::sin(phi), zLo + uni(rng) * height);
        const int ix = int(std::floor(x.x() / cellSize)), iy = int(std::floor(x.y() / cellSize)),
                  iz = int(std::floor(x.z() / cellSize));
        bool free = true;
        for (int dx = -1; dx <= 1 && free; ++dx)
          for (int dy = -1; dy <= 1 && free; ++dy)
            for (int dz = -1; dz <= 1 && free; ++dz) {
              const auto it = grid.find(key(ix + dx, iy + dy, iz + dz));
              if (it == grid.end()) continue;
              for (std::uint32_t q : it->second) {
                const double rr = out.radius[q] + r;
                if ((out.position[q] - x).squaredNorm() < rr * rr) {
                  free = false;
                  break;
                }
              }
            }
        if (!free) continue;
        grid[key(ix, iy, iz)].push_back(std::uint32_t(out.size()));
        appendParticle(out, nextId++, Mobility::free, r, mat.density, x);
        zTop = std::max(zTop, x.z());
        break;
      }
    }
    (void)first;
  }
  // Small random velocities (0.1 % of the free-fall speed over one diameter) break the
  // lattice's symmetry.
  const double v0 = 0.05 * std::sqrt(9.81 * mat.diameter);
  for (std::size_t i = out.size() - count; i < out.size(); ++i)
    out.velocity[i] = v0 * Vec3(2 * uni(rng) - 1, 2 * uni(rng) - 1, 2 * uni(rng) - 1);
  return zTop;
}

}  // namespace wetgran::dem
