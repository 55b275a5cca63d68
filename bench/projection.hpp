#pragma once
// What the measured rates mean for whole runs: the wall time of a preset's protocol
// (settle limit + shear duration; the fill, ~0.1 s of simulated time, not counted) on
// this machine, at each thread count, from the ns per particle-step of the timed runs.
// A preset that was not run (the paper's full ring takes an hour to fill) is projected
// from the largest preset that was, its particle count scaled by the ratio of the two
// configurations' estimates (dem/app/memoryEstimate.hpp) and the same time step (say so
// when the materials differ).
#include <iosfwd>
#include <string>
#include <vector>

#include "bench/benchReport.hpp"
#include "dem/config/parameters.hpp"

namespace wetgran::bench {

struct MeasuredPreset {
  std::string name;
  dem::RunConfig config;
  std::size_t particles = 0;
  double timeStep = 0;  // [s]
};

void printProjections(std::ostream& out, const std::vector<std::string>& names, const std::string& casesDir,
                      const std::vector<MeasuredPreset>& measured, const std::vector<ThroughputRow>& rows,
                      const std::vector<int>& threads);

}  // namespace wetgran::bench
