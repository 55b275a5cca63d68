#pragma once
// `wetgran-dem run` and `wetgran-dem resume`: prepare the run folder, fix the thread
// count, write RUN/config.toml (the resolved text of the configuration as read and
// checked once by dem/config), then hand one session to RunLoop (dem/app/runLoop),
// which drives the experiment (SplitBottomRheometer) through fill -> settle -> shear with its
// ParaView files, raw snapshots, on-line time averaging, checkpoints, progress line
// and clean stop on Ctrl-C or SIGTERM. A resumed run reads the checkpoint's copy of
// the configuration and continues the same trajectory, bit for bit for the same
// thread count, writing the same files as an uninterrupted one.
#include <cstdint>
#include <iosfwd>
#include <string>

#include "dem/config/parameters.hpp"

namespace wetgran::dem::app {

struct DriverOptions {
  std::ostream* out = nullptr;       // progress and messages (nullptr: std::cout)
  bool overwrite = false;            // start afresh in a folder that holds a run
  std::int64_t stopAfterSteps = -1;  // >= 0: stop as if Ctrl-C came after this many steps
                                     // of this session (for tests and benchmarks)
  double chunkSeconds = 1.0;         // wall time of one chunk of steps, about: how soon a
                                     // stop request or the checkpoint clock is seen
};

enum class RunOutcome { finished, stopped };

// Starts a new run of `config` in `folder` (created if needed). Refuses a folder that
// already holds a run unless options.overwrite. Throws std::runtime_error with a
// message for the user on any failure.
RunOutcome startRun(RunConfig config, const std::string& folder, const DriverOptions& options);

// Continues the run in `folder` from its checkpoint.h5.
RunOutcome resumeRun(const std::string& folder, const DriverOptions& options);

}  // namespace wetgran::dem::app
