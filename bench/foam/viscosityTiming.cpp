#include "bench/foam/viscosityTiming.hpp"

#include <chrono>
#include <cstring>

#include "bench/foam/flowState.hpp"
#include "bench/machine.hpp"

namespace wetgran::bench {

std::uint64_t hashDoubles(const double* values, std::size_t n, std::uint64_t hash) {
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &values[i], sizeof bits);
    hash = (hash ^ bits) * 0x100000001b3ull;
  }
  return hash;
}

namespace {

constexpr std::uint64_t kHashStart = 0xcbf29ce484222325ull;

// One run of an entry: wall and CPU seconds of its timed calls alone.
void runOnce(TimedEntry& entry, FlowState& flow, int updates, double& wall, double& cpu,
             std::uint64_t& hash) {
  using Clock = std::chrono::steady_clock;
  wall = cpu = 0;
  hash = kHashStart;
  for (int k = 0; k < updates; ++k) {
    flow.setInstant(k);
    const CpuClock cpuClock;
    const auto t0 = Clock::now();
    entry.update();
    const auto t1 = Clock::now();
    cpu += cpuClock.secondsSince();
    wall += std::chrono::duration<double>(t1 - t0).count();
    hash = hash * 31 + entry.fingerprint();
  }
}

}  // namespace

std::vector<EntryTiming> timeInterleaved(std::vector<TimedEntry>& entries, FlowState& flow,
                                         int updates, int reps) {
  const std::size_t n = entries.size();
  std::vector<EntryTiming> out(n);
  double wall = 0, cpu = 0;
  for (std::size_t e = 0; e < n; ++e) runOnce(entries[e], flow, updates, wall, cpu, out[e].hash);
  for (int rep = 0; rep < reps; ++rep) {
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t e = (j + std::size_t(rep)) % n;
      std::uint64_t hash = 0;
      runOnce(entries[e], flow, updates, wall, cpu, hash);
      out[e].usPerUpdate.push_back(1e6 * wall / updates);
      out[e].cpuUsPerUpdate.push_back(1e6 * cpu / updates);
      out[e].cpuShare.push_back(wall > 0 ? cpu / wall : 0.0);
      // Every run repeats the same instants: a different hash is a model with memory.
      if (hash != out[e].hash) out[e].sameEveryRun = false;
    }
  }
  return out;
}

}  // namespace wetgran::bench
