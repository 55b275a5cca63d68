#include "dem/app/runDriver.hpp"

#include <omp.h>

#include <iostream>
#include <memory>
#include <stdexcept>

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

// An empty run folder at `folderPath`: refuses one that holds a run unless `overwrite`.
RunFolder prepareFolder(const std::string& folderPath, bool overwrite) {
  const RunFolder folder{fs::path(folderPath)};
  if (fs::exists(folder.config()) || fs::exists(folder.checkpoint())) {
    if (!overwrite) {
      throw std::runtime_error(folderPath + " already holds a run (" + folder.config().string() +
                               "). Continue it with `wetgran-dem resume " + folderPath +
                               "`, choose another --out, or pass --overwrite to start afresh.");
    }
    clearRunFolder(folder);
  }
  fs::create_directories(folder.root);
  return folder;
}

}  // namespace

RunOutcome startRun(RunConfig config, const std::string& folderPath, const DriverOptions& options) {
  const RunFolder folder = prepareFolder(folderPath, options.overwrite);
  useThreads(config);
  // The text of config.toml and of every output's metadata records the thread count
  // used; it is written from the values, which it reads back to (what resume reads).
  config = withResolvedText(config);
  config.runId = io::newRunId();  // every file of the run carries it (dem/io/runId.hpp)
  common::writeTextAtomically(folder.config().string(), io::runIdComment(config.runId) + config.sourceText);
  RunLoop loop(config, folder, options, std::make_unique<SplitBottomRheometer>(config));
  return loop.run();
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
