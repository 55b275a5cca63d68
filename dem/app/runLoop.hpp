#pragma once
// The loop of one session of a run (dem/app/runDriver): advances the experiment
// (SplitBottomRheometer) in chunks and, between chunks, writes what the output schedule asks for
// (ParaView files, raw snapshots, the on-line average), prints the progress line (and,
// while shearing, warns once if the material over the static bottom turns with the outer
// wall: dem/experiments/splitBottom/staticBottomRotation.hpp),
// checkpoints at the wall-clock interval, and stops cleanly on Ctrl-C, SIGTERM or
// DriverOptions::stopAfterSteps (checkpoint first).
#include <chrono>
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "dem/app/outputSchedule.hpp"
#include "dem/app/progressMeter.hpp"
#include "dem/app/runDriver.hpp"
#include "dem/app/runFolder.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "dem/config/parameters.hpp"
#include "dem/io/particleSeries.hpp"
#include "dem/experiments/splitBottom/splitBottomRheometer.hpp"

namespace wetgran::dem::app {

class RunLoop {
 public:
  // `config` as checked and converted by the reader (dem/config), with its thread count.
  RunLoop(const RunConfig& config, const RunFolder& folder, const DriverOptions& options,
          std::unique_ptr<SplitBottomRheometer> sim);

  // For resume: outputs up to the checkpoint's step exist already. Throws naming the
  // file if a snapshot in RUN/snapshots belongs to another run (dem/io/runId.hpp) or a
  // sample of the on-line average is missing (resume then refuses rather than average
  // fewer samples; docs/file-formats.md).
  void continueFromCheckpoint();

  RunOutcome run();

 private:
  using Clock = std::chrono::steady_clock;

  std::vector<std::int64_t> sampleSteps() const;
  void requireAverageSnapshots() const;
  void say(const std::string& line);
  bool stopDue() const;
  RunOutcome stop();
  std::int64_t chunk();
  std::int64_t timedChunk() const;
  void afterChunk(Phase before);
  void onPhaseChange(Phase before);
  void emitShearEvents(std::int64_t k);
  void checkpoint();
  void checkStaticBottom();
  void finish();
  std::string writeAverage();

  RunConfig config_;
  RunFolder folder_;
  DriverOptions options_;
  std::ostream& out_;
  std::ofstream log_;
  std::unique_ptr<SplitBottomRheometer> sim_;
  OutputSchedule schedule_;
  io::ParticleSeries series_;
  std::optional<cg::TimeAverage> average_;
  ProgressMeter progress_;
  std::int64_t nextProgress_;
  std::int64_t sessionSteps_ = 0;
  double stepSeconds_ = 0.0;     // wall time of one step in the last chunk (0: none yet)
  std::int64_t lastChunk_ = 0;   // steps asked for in the last chunk
  double shearStart_ = 0.0;
  std::int64_t lastShearEvent_ = -1;
  bool staticBottomWarned_ = false;  // the in-run check warns once per session
  Clock::time_point lastCheckpoint_;
};

}  // namespace wetgran::dem::app
