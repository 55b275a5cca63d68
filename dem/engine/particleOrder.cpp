#include "dem/engine/particleOrder.hpp"

#include "dem/neighbour/neighbourList.hpp"

namespace wetgran::dem {

namespace {

template <class T>
void permute(std::vector<T>& a, const std::vector<std::uint32_t>& perm) {
  std::vector<T> b(a.size());
  for (std::size_t k = 0; k < perm.size(); ++k) b[k] = a[perm[k]];
  a.swap(b);
}

}  // namespace

void wrapIntoHomeCell(Particles& p, const PeriodicBoundary& periodic, const ImageTable& images,
                      std::vector<std::uint64_t>& ids, std::vector<std::uint8_t>& codes,
                      std::vector<std::uint8_t>* slotCodes) {
  if (slotCodes) slotCodes->assign(p.size(), 0);
  if (periodic.kind == PeriodicKind::none) return;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int c = homeImage(periodic, p.position[i]);
    if (c == 0) continue;
    if (slotCodes) (*slotCodes)[i] = std::uint8_t(c);
    p.position[i] = images.position(p.position[i], c);
    p.velocity[i] = images.vector(p.velocity[i], c);
    p.angularVelocity[i] = images.vector(p.angularVelocity[i], c);
    ids.push_back(p.id[i]);
    codes.push_back(std::uint8_t(c));
  }
}

void sortIntoCellOrder(Particles& p, double cellSize) {
  const auto perm = cellOrder(p.position, cellSize);
  permute(p.id, perm);
  permute(p.mobility, perm);
  permute(p.radius, perm);
  permute(p.mass, perm);
  permute(p.inertia, perm);
  permute(p.position, perm);
  permute(p.velocity, perm);
  permute(p.angularVelocity, perm);
  permute(p.force, perm);
  permute(p.torque, perm);
}

}  // namespace wetgran::dem
