#include "dem/engine/threadRanges.hpp"

#include <algorithm>
#include <cstdint>

namespace wetgran::dem {

ThreadRanges singleRange(std::size_t n, int threads) {
  ThreadRanges r;
  r.particles.assign(threads + 1, n);
  r.particles[0] = 0;
  return r;
}

ThreadRanges balancedRanges(const NeighbourList& list, const WallContactList& walls,
                            std::size_t n, int nThreads) {
  ThreadRanges r;
  r.particles.assign(nThreads + 1, n);
  r.particles[0] = 0;
  // The rows' work before the wet list's bridge filter (NeighbourList::rowWork): the
  // same ranges for a filtered and an unfiltered list, so the same bits.
  double pairs = 0.0;
  for (std::size_t i = 0; i < n; ++i) pairs += double(list.work(i));
  const double total = double(n) + 4.0 * pairs;
  double acc = 0.0;
  int t = 1;
  for (std::size_t i = 0; i < n && t < nThreads; ++i) {
    acc += 1.0 + 4.0 * double(list.work(i));
    while (t < nThreads && acc >= total * t / nThreads) r.particles[t++] = i + 1;
  }
  r.walls.assign(nThreads + 1, walls.size());
  for (int k = 0; k <= nThreads; ++k)
    r.walls[k] = std::size_t(std::lower_bound(walls.particle.begin(), walls.particle.end(),
                                              std::uint32_t(r.particles[k])) -
                             walls.particle.begin());
  return r;
}

}  // namespace wetgran::dem
