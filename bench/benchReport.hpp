#pragma once
// Timings of repeated runs and the table the benchmark prints. Every figure is a
// median of runs made in this process, interleaved across codes and thread counts so
// that a neighbour's load on the shared machine hits all of them alike.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "dem/core/particles.hpp"
#include "dem/core/snapshot.hpp"

namespace wetgran::bench {

struct ThroughputRow {
  std::string system;  // "peer slab", "quick", ...
  std::string code;    // "wetgran" or "LIGGGHTS"
  int threads = 1;     // OpenMP threads (wetgran) or MPI processes (LIGGGHTS)
  std::size_t particles = 0;  // all particles, glued ones included (as LIGGGHTS counts)
  std::int64_t steps = 0;     // timed steps per run
  std::vector<double> seconds;     // wall-clock time of each repetition
  std::vector<double> cpuSeconds;  // CPU time of each repetition, all threads/processes

  // Median over the repetitions of CPU time / (wall time x threads): well below 1 means
  // the run was starved by other jobs on a shared machine.
  double cpuShare() const;
  // particles * steps / median CPU time: at 1 thread the best estimate of the speed on
  // an idle core when the machine is shared (at 2 threads it also counts spin-waiting).
  double particleStepsPerCpuSecond() const;
  double medianSeconds() const;
  double particleStepsPerSecond() const;  // particles * steps / median time
};

// Runs `work` once and appends its wall-clock and CPU time to `row`.
void timeRun(ThroughputRow& row, const std::function<void()>& work);

// Per-system figures besides throughput, measured in the same run.
struct SystemFigures {
  std::string system;
  std::size_t particles = 0;
  std::size_t freeParticles = 0;
  double contactsPerFreeParticle = 0;  // particle-particle contacts (delta > 0), glued included
  double engineBytesPerParticle = 0;   // DemEngine::memoryBytes() / N
  double residentBytesPerParticle = 0; // growth of the process' RSS while set up and run / N
  long rebuildsPerRun = -1;            // neighbour-list rebuilds in one timed run
  // LIGGGHTS' own figures for the same system, where it ran (-1: not run).
  double liggghtsContactsPerParticle = -1;  // compute contact/atom averaged over the free group
  double liggghtsBytesPerParticle = -1;     // "Memory usage per processor" x processes / N
  long liggghtsRebuilds = -1;               // "Neighbor list builds" of the timed run
};

// Mean number of particle-particle contacts (delta > 0) of a free particle, contacts
// with glued particles included: what LIGGGHTS' compute contact/atom averages.
double contactsPerFreeParticle(const std::vector<dem::Mobility>& mobility,
                               const std::vector<dem::ContactRecord>& contacts);

void printSystemFigures(std::ostream& out, const SystemFigures& f);

// The row of `code` at `threads` in `rows` for `system`, or nullptr.
const ThroughputRow* findRow(const std::vector<ThroughputRow>& rows, const std::string& system,
                             const std::string& code, int threads);

void printThroughputTable(std::ostream& out, const std::vector<ThroughputRow>& rows);

// "wetgran/LIGGGHTS at 1 thread: 3.1x" (by wall clock, and by CPU time at 1 thread) and
// "speed-up 1 -> 2 threads" lines.
// wetgran's wet system against its dry one at each thread count (both of this run).
void printWetOverDry(std::ostream& out, const std::vector<ThroughputRow>& rows, const std::string& wet,
                     const std::string& dry, const std::vector<int>& threads);

void printRatios(std::ostream& out, const std::vector<ThroughputRow>& rows,
                 const std::string& system, const std::vector<int>& threads);

}  // namespace wetgran::bench
