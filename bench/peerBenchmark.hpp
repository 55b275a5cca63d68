#pragma once
// The peer benchmark: wetgran and LIGGGHTS on the same packing of the periodic slab
// (bench/peer/), same N, contact law, parameters, time step and number of steps, timed
// in the same process run at each thread count.
#include <iosfwd>
#include <string>
#include <vector>

#include "bench/benchReport.hpp"

namespace wetgran::bench {

struct PeerBenchOptions {
  std::string peerDir;   // in.settle and in.bench
  std::string workDir;   // LIGGGHTS runs and its outputs (never inside the repository)
  int nrep = 5;          // copies of the 10 000-particle slab along x
  int npre = 1000;       // untimed steps from the settled packing into the sheared state
  int nbench = 2000;     // timed steps per run
  int reps = 3;          // runs per code and thread count (medians are printed)
  std::vector<int> threads{1, 2};
  bool withLiggghts = true;  // run LIGGGHTS where it is installed
  // Which variant: in.bench (dry) or in.bench_wet (liquid bridges), and its name.
  std::string input = "in.bench";
  std::string system = "peer slab";
};

struct PeerBenchResult {
  std::vector<ThroughputRow> rows;
  SystemFigures figures;
  std::string packingSource;  // which code settled the packing, and where it is
  bool liggghtsRan = false;
  std::string liggghtsNote;   // why it did not run, if it did not
};

PeerBenchResult runPeerBenchmark(const PeerBenchOptions& options, std::ostream& progress);

}  // namespace wetgran::bench
