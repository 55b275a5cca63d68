#pragma once
// The preset benchmark: a split-bottom preset of cases/dem/ (quick, quarter) run through
// fill and settle into its shear phase, then timed there at each thread count, every
// timed run starting from the same captured state.
#include <iosfwd>
#include <string>
#include <vector>

#include "bench/benchReport.hpp"
#include "dem/config/parameters.hpp"

namespace wetgran::bench {

struct PresetBenchOptions {
  std::string casesDir;         // holds NAME.toml (the repository's cases/dem)
  std::string workDir;          // cached start states
  double maxSettleTime = 0.5;   // [s]; the preset's own limit if that is shorter
  std::vector<int> threads{1, 2};
  int reps = 3;
  long shearSteps = 5000;       // untimed shear steps before the timings
  long steps = 1000;            // timed steps per run
};

struct PresetBenchResult {
  std::vector<ThroughputRow> rows;
  SystemFigures figures;
  std::string note;  // what was run: fill/settle steps, simulated times
  double timeStep = 0;  // [s], for the projections (projection.hpp)
  dem::RunConfig presetConfig;  // as its file has it (the projections' protocol)
  // What the run does every sampling interval of the on-line average (0.05 s, the
  // paper's): the snapshot of the state, its addition to the time average, the snapshot
  // file; medians of a few repetitions [s], and the step time at 1 thread.
  double snapshotSeconds = 0, averageAddSeconds = 0, snapshotFileSeconds = 0;
  double stepSeconds = 0;
  long stepsPerSample = 0;
};

// The cost of on-line averaging against the steps of one sampling interval.
void printAveragingCost(std::ostream& out, const std::string& name, const PresetBenchResult& r);

PresetBenchResult runPresetBenchmark(const std::string& name, const PresetBenchOptions& options,
                                     std::ostream& progress);

}  // namespace wetgran::bench
