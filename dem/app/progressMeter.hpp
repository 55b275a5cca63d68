#pragma once
// The progress line a run prints every output.progress_interval_steps steps:
//   step 120000  shear  t = 1.4400 s  shear 0.4000 / 2.0000 s  2345 steps/s  ETA 9m52s
// The ETA covers the rest of the whole protocol; before shearing it assumes settling
// takes its full protocol.max_settle_time_s, so it is an upper bound ("ETA <= ...").
#include <chrono>
#include <cstdint>
#include <string>

#include "dem/config/parameters.hpp"
#include "dem/experiments/splitBottom/splitBottomRheometer.hpp"

namespace wetgran::dem::app {

class ProgressMeter {
 public:
  ProgressMeter(const RunConfig& config, double timeStep, std::int64_t step);
  // One line for the state of `sim` now; the rate is measured since the previous call.
  std::string line(const SplitBottomRheometer& sim);
  // Steps per second over the whole session so far.
  double sessionRate(std::int64_t step) const;
  double sessionSeconds() const;

 private:
  using Clock = std::chrono::steady_clock;
  double dt_;
  double shearDuration_;
  double maxSettleTime_;
  std::int64_t startStep_, lastStep_;
  Clock::time_point start_, last_;
  double rate_ = 0.0;  // smoothed steps per second
};

// "1h02m05s", "9m52s", "12s".
std::string formatDuration(double seconds);

}  // namespace wetgran::dem::app
