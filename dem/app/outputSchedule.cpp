#include "dem/app/outputSchedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wetgran::dem::app {

namespace {
constexpr std::int64_t never = std::numeric_limits<std::int64_t>::max();
}  // namespace

OutputSchedule::OutputSchedule(const RunConfig& c, double timeStep)
    : dt_(timeStep), final_(std::llround(c.protocol.shearDuration / timeStep)) {
  const double duration = c.protocol.shearDuration;
  vtk_ = Series{true, 0.0, c.output.vtkInterval, duration, dt_};
  snapshots_ = Series{c.output.writeSnapshots, c.output.snapshotStart, c.output.snapshotInterval,
                      duration, dt_};
  samples_ = Series{c.averaging.online, c.averaging.start, c.averaging.interval,
                    std::min(duration, c.averaging.end), dt_};
}

std::int64_t OutputSchedule::Series::stepOfInstant(std::int64_t n) const {
  return std::llround((start + static_cast<double>(n) * interval) / dt);
}

bool OutputSchedule::Series::due(std::int64_t k) const {
  if (!on) return false;
  const std::int64_t n = std::llround((static_cast<double>(k) * dt - start) / interval);
  // An instant a hair beyond `end` (rounding of the decimal interval) still counts.
  const double tolerance = 1e-9 * interval;
  return n >= 0 && stepOfInstant(n) == k && start + static_cast<double>(n) * interval <= end + tolerance;
}

std::int64_t OutputSchedule::Series::nextAfter(std::int64_t k) const {
  if (!on) return never;
  const double tolerance = 1e-9 * interval;
  std::int64_t n = std::max<std::int64_t>(
      0, static_cast<std::int64_t>(std::floor((static_cast<double>(k) * dt - start) / interval)));
  for (;; ++n) {
    if (start + static_cast<double>(n) * interval > end + tolerance) return never;
    const std::int64_t step = stepOfInstant(n);
    if (step > k) return step;
  }
}

OutputSchedule::Events OutputSchedule::at(std::int64_t k) const {
  Events e;
  e.vtk = vtk_.due(k) || k == final_;
  e.snapshot = snapshots_.due(k) || samples_.due(k);
  return e;
}

std::int64_t OutputSchedule::nextAfter(std::int64_t k) const {
  const std::int64_t next =
      std::min({vtk_.nextAfter(k), snapshots_.nextAfter(k), samples_.nextAfter(k)});
  return std::min(next, std::max(k + 1, final_));
}

bool OutputSchedule::snapshotAfter(std::int64_t k) const {
  return std::min(snapshots_.nextAfter(k), samples_.nextAfter(k)) <= final_;
}

std::int64_t OutputSchedule::stepOf(double shearTime) const { return std::llround(shearTime / dt_); }

std::vector<std::int64_t> OutputSchedule::sampleStepsUpTo(std::int64_t upTo) const {
  std::vector<std::int64_t> steps;
  for (std::int64_t k = samples_.on && samples_.due(0) ? 0 : samples_.nextAfter(0); k <= upTo;
       k = samples_.nextAfter(k)) {
    if (samples_.due(k)) steps.push_back(k);
  }
  return steps;
}

}  // namespace wetgran::dem::app
