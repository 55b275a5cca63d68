#include "dem/app/runDriver.hpp"

#include <omp.h>

#include <iostream>
#include <memory>
#include <stdexcept>

#include "dem/app/memoryEstimate.hpp"
#include "dem/app/runFolder.hpp"
#include "dem/app/runLoop.hpp"
#include "dem/coarse_graining/fieldsFile.hpp"
#include "dem/config/configReader.hpp"
#include "dem/config/configWriter.hpp"
#include "common/atomicWrite.hpp"
#include "dem/io/checkpointFile.hpp"
#include "dem/io/runId.hpp"
#include "dem/experiments/splitBottom/splitBottomRheometer.hpp"

namespace wetgran::dem::app {

namespace fs = std::filesystem;

namespace {

void useThreads(RunConfig& config) {
  if (config.threads == 0) config.threads = omp_get_max_threads();
  omp_set_num_threads(config.threads);
}

// Removes what a previous run left in `folder` (only the files a run writes: the
// fields file with every companion cg::writeFields puts beside it).
void clearRunFolder(const RunFolder& folder) {
  for (const fs::path& p : {folder.config(), folder.checkpoint(), folder.log(), folder.root / "particles.pvd"}) {
    fs::remove(p);
  }
  for (const std::string& p : cg::fieldsFilesFor(folder.fields().string())) fs::remove(p);
  fs::remove_all(folder.root / "particles");
  fs::remove_all(folder.snapshots());
}

// Refuses a folder that holds a run unless `overwrite`; changes nothing.
void refuseHeldFolder(const RunFolder& folder, bool overwrite) {
  if (overwrite || !(fs::exists(folder.config()) || fs::exists(folder.checkpoint()))) return;
  const std::string path = folder.root.string();
  const std::string how = fs::exists(folder.checkpoint())
                              ? "Continue it with `wetgran-dem resume " + path + "`, choose"
                              : "It has no checkpoint to resume from: choose";
  throw std::runtime_error(path + " already holds a run (" + folder.config().string() + "). " + how +
                           " another --out, or pass --overwrite to start afresh.");
}

// Undoes a start that failed before its loop ran: the files it wrote and, if it made
// it, the folder (only when empty), so that the same command can be given again.
void undoStart(const RunFolder& folder, bool folderExisted) {
  std::error_code ignored;
  clearRunFolder(folder);
  if (!folderExisted && fs::is_empty(folder.root, ignored)) fs::remove(folder.root, ignored);
}

}  // namespace

RunOutcome startRun(RunConfig config, const std::string& folderPath, const DriverOptions& options) {
  const RunFolder folder{fs::path(folderPath)};
  refuseHeldFolder(folder, options.overwrite);
  useThreads(config);
  // The text of config.toml and of every output's metadata records the thread count
  // used; it is written from the values, which it reads back to (what resume reads).
  config = withResolvedText(config);
  config.runId = io::newRunId();  // every file of the run carries it (dem/io/runId.hpp)
  requireMemoryFor(config);  // before anything is allocated: refused with the estimate
  // Build the cell before touching the folder: a start that fails here (no particles
  // fit, no memory) leaves the folder, and an old run in it, as they were.
  auto sim = std::make_unique<SplitBottomRheometer>(config);
  const bool existed = fs::exists(folder.root);
  std::unique_ptr<RunLoop> loop;
  try {
    if (options.overwrite) clearRunFolder(folder);
    fs::create_directories(folder.root);
    common::writeTextAtomically(folder.config().string(),
                                io::runIdComment(config.runId) + config.sourceText);
    loop = std::make_unique<RunLoop>(config, folder, options, std::move(sim));
  } catch (...) {
    undoStart(folder, existed);
    throw;
  }
  return loop->run();
}

RunOutcome resumeRun(const std::string& folderPath, const DriverOptions& options) {
  const RunFolder folder{fs::path(folderPath)};
  if (!fs::exists(folder.checkpoint())) {
    throw std::runtime_error(folderPath + ": no checkpoint.h5 to resume from (was the run started "
                             "with `wetgran-dem run ... --out " + folderPath + "`?)");
  }
  const io::Checkpoint checkpoint = io::readCheckpoint(folder.checkpoint().string());
  // The checkpoint's own copy of the resolved configuration, so that an edited
  // config.toml cannot silently change the continued trajectory.
  RunConfig config = configFromText(checkpoint.configText, folder.checkpoint().string() + ":/metadata/config");
  config.sourceFile = folder.config().string();
  config.runId = checkpoint.runId;  // resume keeps the run's id
  const std::string configId = io::runIdOfConfigFile(folder.config().string());
  if (!configId.empty()) {
    io::requireSameRun(folder.config().string(), configId, folder.checkpoint().string(), checkpoint.runId);
  }
  useThreads(config);
  requireMemoryFor(config);
  if (checkpoint.state.phase == Phase::done) {
    std::ostream& out = options.out ? *options.out : std::cout;
    out << folderPath << ": the run is already complete (step " << checkpoint.state.step
        << "); nothing to resume" << std::endl;
    return RunOutcome::finished;
  }
  RunLoop loop(config, folder, options, std::make_unique<SplitBottomRheometer>(config, checkpoint.state));
  loop.continueFromCheckpoint();
  return loop.run();
}

}  // namespace wetgran::dem::app
