#pragma once
// When the shear phase writes what, in whole shear steps k (shear time = k * dt), so
// that an uninterrupted and a resumed run write exactly the same outputs. Intervals
// are rounded to whole time steps.
//   VTK particle files  at k = 0, every output.vtk_interval_s, and at the end;
//   raw snapshots       every output.snapshot_interval_s from output.snapshot_start_s
//                       (if output.snapshots), plus, when averaging.online, every
//                       averaging.interval_s from averaging.start_s to averaging.end_s
//                       (the on-line average is rebuilt from these files on resume).
#include <cstdint>
#include <vector>

#include "dem/config/parameters.hpp"

namespace wetgran::dem::app {

class OutputSchedule {
 public:
  OutputSchedule(const RunConfig& config, double timeStep);

  struct Events {
    bool vtk = false;
    bool snapshot = false;
    bool any() const { return vtk || snapshot; }
  };
  // What is due at shear step k (k = finalStep() is the last state of the shear).
  Events at(std::int64_t k) const;
  // The first k' > k at which something is due (at most finalStep()).
  std::int64_t nextAfter(std::int64_t k) const;
  std::int64_t finalStep() const { return final_; }
  // Whether a raw snapshot is due at some shear step after k (the bridge events recorded
  // for the next one would otherwise be kept for nothing).
  bool snapshotAfter(std::int64_t k) const;
  std::int64_t stepOf(double shearTime) const;
  // The shear steps k <= upTo of the on-line average's samples (none unless
  // averaging.online): the snapshots a resume must find to rebuild the average.
  std::vector<std::int64_t> sampleStepsUpTo(std::int64_t upTo) const;

 private:
  // Instants start + n * interval (n = 0, 1, ...) up to `end`, each rounded to the
  // nearest whole shear step on its own, so rounding does not accumulate (the last
  // instant of a window that ends with the shear stays inside it).
  struct Series {
    bool on = false;
    double start = 0.0, interval = 1.0, end = 0.0, dt = 1.0;
    std::int64_t stepOfInstant(std::int64_t n) const;
    bool due(std::int64_t k) const;
    std::int64_t nextAfter(std::int64_t k) const;
  };
  double dt_;
  std::int64_t final_;
  Series vtk_, snapshots_, samples_;
};

}  // namespace wetgran::dem::app
