#include "dem/neighbour/neighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace wetgran::dem {

// A dense grid of cells over a bounding box; entries sorted by cell (counting sort,
// stable, so the order inside a cell is the order of insertion).
struct CellGrid {
  Vec3 lo;
  double inv = 1.0;
  int nx = 1, ny = 1, nz = 1;
  std::vector<std::uint32_t> cellStart;

  void setUp(const std::vector<Vec3>& pts, double cellSize) {
    Vec3 mn = Vec3::Constant(1e300), mx = Vec3::Constant(-1e300);
    for (const Vec3& p : pts) {
      mn = mn.cwiseMin(p);
      mx = mx.cwiseMax(p);
    }
    if (pts.empty()) mn = mx = Vec3::Zero();
    lo = mn;
    // Cap the grid at ~8 cells per entry so a sparse box does not cost memory.
    double size = cellSize;
    for (;;) {
      inv = 1.0 / size;
      nx = std::max(1, int((mx.x() - mn.x()) * inv) + 1);
      ny = std::max(1, int((mx.y() - mn.y()) * inv) + 1);
      nz = std::max(1, int((mx.z() - mn.z()) * inv) + 1);
      if (double(nx) * ny * nz <= 8.0 * double(pts.size()) + 64.0) break;
      size *= 1.25;
    }
  }
  int cx(double v) const { return std::min(nx - 1, std::max(0, int((v - lo.x()) * inv))); }
  int cy(double v) const { return std::min(ny - 1, std::max(0, int((v - lo.y()) * inv))); }
  int cz(double v) const { return std::min(nz - 1, std::max(0, int((v - lo.z()) * inv))); }
  std::size_t cell(const Vec3& p) const {
    return (std::size_t(cz(p.z())) * ny + cy(p.y())) * nx + cx(p.x());
  }
};

NeighbourSearch::NeighbourSearch(const NeighbourSearchInput& in) : in_(in) {
  const auto& x = *in.positions;
  const auto& rad = *in.radius;
  const std::size_t n = x.size();
  const double rMax = n ? *std::max_element(rad.begin(), rad.end()) : 0.0;
  const double cut = 2.0 * rMax + in.extraRange + in.skin;  // largest listed centre distance
  const ImageTable images(in.periodic);

  // Entries: every particle, plus images of those within `cut` of a seam face; their
  // slots and image codes.
  std::vector<Vec3> pts(x.begin(), x.end());
  std::vector<std::uint32_t> who(n);
  std::vector<std::uint8_t> code(n, 0);
  std::iota(who.begin(), who.end(), 0u);
  if (in.periodic.kind != PeriodicKind::none) {
    for (std::size_t i = 0; i < n; ++i) {
      // Near the lower face: its image one period up (+) lands beyond the upper face.
      if (distanceToSeam(in.periodic, x[i], 0) < cut) {
        pts.push_back(images.position(x[i], 1));
        who.push_back(std::uint32_t(i));
        code.push_back(1);
      }
      if (distanceToSeam(in.periodic, x[i], 1) < cut) {
        pts.push_back(images.position(x[i], 2));
        who.push_back(std::uint32_t(i));
        code.push_back(2);
      }
    }
  }

  grid_ = std::make_unique<CellGrid>();
  grid_->setUp(pts, cut);
  const CellGrid& grid = *grid_;
  const std::size_t ncell = std::size_t(grid.nx) * grid.ny * grid.nz;
  cellStart_.assign(ncell + 1, 0);
  std::vector<std::size_t> cellOf(pts.size());
  for (std::size_t e = 0; e < pts.size(); ++e) {
    cellOf[e] = grid.cell(pts[e]);
    ++cellStart_[cellOf[e] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cellStart_[c + 1] += cellStart_[c];
  const auto& mob = *in.mobility;
  const std::size_t entries = pts.size();
  cellPts_.resize(entries);
  cellWho_.resize(entries);
  cellCode_.resize(entries);
  cellRadius_.resize(entries);
  cellFree_.resize(entries);
  std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t e = 0; e < entries; ++e) {
    const std::uint32_t s = fill[cellOf[e]]++;
    const std::uint32_t j = who[e];
    cellPts_[s] = pts[e];
    cellWho_[s] = j;
    cellCode_[s] = code[e];
    cellRadius_[s] = rad[j];
    cellFree_[s] = mob[j] == Mobility::free ? 1 : 0;
  }
}

NeighbourSearch::~NeighbourSearch() = default;

std::size_t NeighbourSearch::particleCount() const { return in_.positions->size(); }

void NeighbourSearch::searchRows(std::size_t lo, std::size_t hi, NeighbourList& rows) const {
  const auto& x = *in_.positions;
  const auto& rad = *in_.radius;
  const auto& mob = *in_.mobility;
  const CellGrid& grid = *grid_;
  rows.first.clear();
  rows.second.clear();
  rows.image.clear();
  rows.rowStart.assign(hi - lo + 1, 0);
  rows.rowWork.assign(hi - lo, 0);
  const NeighbourList* prev = in_.previous;
  const std::uint8_t* prevBridge = in_.previousBridge;
  // Whether (i, j) has an intact bridge in the list being replaced (its row i, the
  // same slots).
  const auto hadBridge = [&](std::size_t i, std::uint32_t j) {
    for (std::size_t k = prev->rowStart[i]; k < prev->rowStart[i + 1]; ++k)
      if (prev->second[k] == j && prevBridge[k] != 0) return true;
    return false;
  };
  rows.first.reserve(8 * (hi - lo));
  rows.second.reserve(8 * (hi - lo));
  rows.image.reserve(8 * (hi - lo));
  for (std::size_t i = lo; i < hi; ++i) {
    rows.rowStart[i - lo] = rows.first.size();
    const Vec3& xi = x[i];
    const double radI = rad[i];
    const bool freeI = mob[i] == Mobility::free;
    const int ix = grid.cx(xi.x()), iy = grid.cy(xi.y()), iz = grid.cz(xi.z());
    for (int dz = -1; dz <= 1; ++dz) {
      const int kz = iz + dz;
      if (kz < 0 || kz >= grid.nz) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int ky = iy + dy;
        if (ky < 0 || ky >= grid.ny) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int kx = ix + dx;
          if (kx < 0 || kx >= grid.nx) continue;
          const std::size_t c = (std::size_t(kz) * grid.ny + ky) * grid.nx + kx;
          for (std::uint32_t s = cellStart_[c]; s < cellStart_[c + 1]; ++s) {
            const std::uint32_t j = cellWho_[s];
            if (j <= i) continue;  // half list; the seam pair is found from its lower slot
            if (!freeI && !cellFree_[s]) continue;
            const double range = radI + cellRadius_[s] + in_.extraRange + in_.skin;
            const double d2 = (cellPts_[s] - xi).squaredNorm();
            if (d2 >= range * range) continue;
            ++rows.rowWork[i - lo];
            if (prev) {
              const double reach = radI + cellRadius_[s] + in_.skin;
              if (d2 >= reach * reach && !hadBridge(i, j)) continue;
            }
            rows.first.push_back(std::uint32_t(i));
            rows.second.push_back(j);
            rows.image.push_back(cellCode_[s]);
          }
        }
      }
    }
  }
  rows.rowStart[hi - lo] = rows.first.size();
}

void joinRows(const std::vector<NeighbourList>& parts, NeighbourList& list) {
  std::size_t pairs = 0, rowCount = 0;
  for (const NeighbourList& part : parts) {
    pairs += part.size();
    rowCount += part.rowStart.size() - 1;
  }
  list.first.resize(pairs);
  list.second.resize(pairs);
  list.image.resize(pairs);
  list.rowStart.resize(rowCount + 1);
  list.rowWork.clear();
  list.rowWork.reserve(rowCount);
  std::size_t k = 0, row = 0;
  for (const NeighbourList& part : parts) {
    std::copy(part.first.begin(), part.first.end(), list.first.begin() + std::ptrdiff_t(k));
    std::copy(part.second.begin(), part.second.end(), list.second.begin() + std::ptrdiff_t(k));
    std::copy(part.image.begin(), part.image.end(), list.image.begin() + std::ptrdiff_t(k));
    for (std::size_t r = 0; r + 1 < part.rowStart.size(); ++r) list.rowStart[row++] = k + part.rowStart[r];
    for (std::size_t r = 0; r + 1 < part.rowStart.size(); ++r)
      list.rowWork.push_back(part.rowWork.empty() ? std::uint32_t(part.rowPairs(r)) : part.rowWork[r]);
    k += part.size();
  }
  list.rowStart[rowCount] = k;
}

NeighbourList buildNeighbourList(const NeighbourSearchInput& in) {
  const NeighbourSearch search(in);
  std::vector<NeighbourList> parts(1);
  search.searchRows(0, search.particleCount(), parts[0]);
  NeighbourList list;
  joinRows(parts, list);
  return list;
}

std::vector<std::uint32_t> cellOrder(const std::vector<Vec3>& positions, double cellSize) {
  CellGrid grid;
  grid.setUp(positions, cellSize);
  std::vector<std::size_t> key(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) key[i] = grid.cell(positions[i]);
  std::vector<std::uint32_t> perm(positions.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::stable_sort(perm.begin(), perm.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return perm;
}

}  // namespace wetgran::dem
