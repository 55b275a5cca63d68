#pragma once
// The preset benchmark: a split-bottom preset of cases/dem/ (quick, quarter) run through
// fill and settle into its shear phase, then timed there at each thread count, every
// timed run starting from the same captured state.
#include <iosfwd>
#include <string>
#include <vector>

#include "bench/benchReport.hpp"

namespace wetgran::bench {

struct PresetBenchOptions {
  std::string casesDir;         // holds NAME.toml (the repository's cases/dem)
  std::string workDir;          // cached start states
  double maxSettleTime = 0.1;   // [s]; the preset's own limit if that is shorter
  std::vector<int> threads{1, 2};
  int reps = 3;
  long shearSteps = 1000;       // untimed shear steps before the timings
  long steps = 1000;            // timed steps per run
};

struct PresetBenchResult {
  std::vector<ThroughputRow> rows;
  SystemFigures figures;
  std::string note;  // what was run: fill/settle steps, simulated times
};

PresetBenchResult runPresetBenchmark(const std::string& name, const PresetBenchOptions& options,
                                     std::ostream& progress);

}  // namespace wetgran::bench
