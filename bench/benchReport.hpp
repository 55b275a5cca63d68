#pragma once
// Timings of repeated runs and the table the benchmark prints. Every figure is a
// median of runs made in this process, interleaved across codes and thread counts so
// that a neighbour's load on the shared machine hits all of them alike.
#include <cstdint>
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
  std::vector<double> seconds;  // one wall-clock time per repetition

  double medianSeconds() const;
  double particleStepsPerSecond() const;  // particles * steps / median time
};

// Per-system figures besides throughput, measured in the same run.
struct SystemFigures {
  std::string system;
  std::size_t particles = 0;
  std::size_t freeParticles = 0;
  double contactsPerFreeParticle = 0;  // particle-particle contacts (delta > 0), glued included
  double engineBytesPerParticle = 0;   // DemSystem::memoryBytes() / N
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

// "wetgran/LIGGGHTS at 1 thread: 3.1x" and "speed-up 1 -> 2 threads" lines.
void printRatios(std::ostream& out, const std::vector<ThroughputRow>& rows,
                 const std::string& system, const std::vector<int>& threads);

}  // namespace wetgran::bench
