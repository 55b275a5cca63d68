#pragma once
// How the engine's threads share the work (docs/dem-engine.md): each thread owns a
// contiguous range of particle slots, balanced by work at each list rebuild (a pair
// costs about four times a particle update), and the wall contacts of its particles.
#include <cstddef>
#include <vector>

#include "dem/neighbour/contactHistory.hpp"
#include "dem/neighbour/neighbourList.hpp"

namespace wetgran::dem {

struct ThreadRanges {
  std::vector<std::size_t> particles;  // thread t owns slots [particles[t], particles[t+1])
  std::vector<std::size_t> walls;      // and wall contacts [walls[t], walls[t+1])
};

// Before the first list: thread 0 owns everything.
ThreadRanges singleRange(std::size_t particleCount, int threads);

ThreadRanges balancedRanges(const NeighbourList& list, const WallContactList& walls,
                            std::size_t particleCount, int threads);

}  // namespace wetgran::dem
