#pragma once
// Interleaved timing of viscosity updates (viscosityModel::correct()) on one mesh: each
// entry runs `updates` updates per run, each on a new instant of the flow (FlowState,
// set outside the timed call), for `reps` runs; the order of the entries rotates from
// run to run, so a neighbour's load on a shared machine falls on all of them alike.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace wetgran::bench {

class FlowState;

struct TimedEntry {
  std::string label;  // the flow rule's file name, or what is timed
  std::string model;  // the viscosity model's type name
  std::function<void()> update;
  // Bits of the field the update made (internal and boundary values), hashed after
  // every update, untimed: equal hashes mean equal results, update by update.
  std::function<std::uint64_t()> fingerprint;
};

struct EntryTiming {
  std::vector<double> usPerUpdate;  // one per run [microseconds]
  std::vector<double> cpuUsPerUpdate;  // CPU time of the timed calls, per run [microseconds]
  std::vector<double> cpuShare;     // CPU time / wall time of the timed calls, per run
  std::uint64_t hash = 0;           // of every update's field, in update order
  bool sameEveryRun = true;         // every run gave that hash (no memory between calls)
};

// One untimed warm-up run per entry, then `reps` timed runs of each.
std::vector<EntryTiming> timeInterleaved(std::vector<TimedEntry>& entries, FlowState& flow,
                                         int updates, int reps);

// FNV-1a-style hash of the bit patterns of doubles, continued from `hash`.
std::uint64_t hashDoubles(const double* values, std::size_t n, std::uint64_t hash);

}  // namespace wetgran::bench
