#include "dem/app/coarseGrainCommand.hpp"

#include <ostream>
#include <stdexcept>

#include "dem/app/runFolder.hpp"
#include "dem/app/snapshotList.hpp"
#include "dem/coarse_graining/fieldsFile.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "dem/config/configReader.hpp"
#include "dem/io/snapshotFile.hpp"

namespace wetgran::dem::app {

std::size_t coarseGrainRun(const std::string& runFolder, const CoarseGrainOptions& options,
                           std::ostream& out) {
  const RunFolder folder{runFolder};
  const std::string configPath = options.configPath.empty() ? folder.config().string() : options.configPath;
  const RunConfig config = loadConfig(configPath);
  const std::vector<SnapshotFile> files = listSnapshots(folder.snapshots());
  if (files.empty()) {
    throw std::runtime_error(folder.snapshots().string() +
                             ": no snapshot_*.h5 files (does the run write output.snapshots?)");
  }
  cg::TimeAverage average(config);
  for (const SnapshotFile& file : files) average.add(readSnapshot(file.path.string()));
  if (average.sampleCount() == 0) {
    throw std::runtime_error(runFolder + ": none of the " + std::to_string(files.size()) +
                             " snapshots lies in the averaging window [averaging] start_s = " +
                             std::to_string(config.averaging.start) + " to end_s = " +
                             std::to_string(config.averaging.end) + " (" + configPath + ")");
  }
  const std::string h5 = options.outPath.empty() ? folder.fields().string() : options.outPath;
  cg::writeFields(h5, average.evaluate(), config);
  out << "coarse-grained " << average.sampleCount() << " of " << files.size()
      << " snapshots -> " << h5 << ", " << cg::xdmfPathFor(h5) << ", " << cg::csvPathFor(h5)
      << std::endl;
  return average.sampleCount();
}

}  // namespace wetgran::dem::app
