#include "dem/app/coarseGrainCommand.hpp"

#include <filesystem>
#include <ostream>
#include <utility>
#include <stdexcept>

#include "dem/app/runFolder.hpp"
#include "dem/app/snapshotList.hpp"
#include "dem/coarse_graining/fieldsFile.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "dem/config/configReader.hpp"
#include "dem/io/runId.hpp"
#include "dem/io/snapshotFile.hpp"

namespace wetgran::dem::app {

namespace {

// The run's id and the file it comes from: RUN/config.toml's line, else the
// checkpoint's, else (a run from before run ids) the first snapshot's.
std::pair<std::string, std::string> runIdentity(const RunFolder& folder, const std::vector<SnapshotFile>& files) {
  const std::string fromConfig = io::runIdOfConfigFile(folder.config().string());
  if (!fromConfig.empty()) return {fromConfig, folder.config().string()};
  if (std::filesystem::exists(folder.checkpoint())) {
    const std::string fromCheckpoint = io::runIdOf(folder.checkpoint().string());
    if (!fromCheckpoint.empty()) return {fromCheckpoint, folder.checkpoint().string()};
  }
  return {io::runIdOf(files.front().path.string()), files.front().path.string()};
}

}  // namespace

std::size_t coarseGrainRun(const std::string& runFolder, const CoarseGrainOptions& options,
                           std::ostream& out) {
  const RunFolder folder{runFolder};
  const std::string configPath = options.configPath.empty() ? folder.config().string() : options.configPath;
  RunConfig config = loadConfig(configPath);
  const std::vector<SnapshotFile> files = listSnapshots(folder.snapshots());
  if (files.empty()) {
    throw std::runtime_error(folder.snapshots().string() +
                             ": no snapshot_*.h5 files (does the run write output.snapshots?)");
  }
  // Only the run's own snapshots enter its fields (issue 17 item 4).
  const auto [runId, reference] = runIdentity(folder, files);
  for (const SnapshotFile& file : files) {
    io::requireSameRun(file.path.string(), io::runIdOf(file.path.string()), reference, runId);
  }
  config.runId = runId;
  cg::TimeAverage average(config);
  for (const SnapshotFile& file : files) average.add(readSnapshot(file.path.string()));
  if (average.sampleCount() == 0) {
    throw std::runtime_error(runFolder + ": none of the " + std::to_string(files.size()) +
                             " snapshots lies in the averaging window [averaging] start_s = " +
                             std::to_string(config.averaging.start) + " to end_s = " +
                             std::to_string(config.averaging.end) + " (" + configPath + ")");
  }
  const std::string h5 = options.outPath.empty() ? folder.fields().string() : options.outPath;
  const cg::Fields fields = average.evaluate();
  cg::writeFields(h5, fields, config);
  out << "coarse-grained " << average.sampleCount() << " of " << files.size()
      << " snapshots -> " << h5 << ", " << cg::xdmfPathFor(h5) << ", " << cg::csvPathFor(h5) << ", "
      << cg::shearBandsCsvPathFor(h5) << std::endl;
  // The event densities need the events between the snapshots, which only the files say.
  out << "liquid-bridge events: " << fields.bridgeEvents << "\n" << cg::verdictLine(fields.verdict) << std::endl;
  for (const std::string& w : fields.warnings) out << "warning: fields: " << w << std::endl;
  return average.sampleCount();
}

}  // namespace wetgran::dem::app
