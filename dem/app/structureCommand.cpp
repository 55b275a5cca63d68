#include "dem/app/structureCommand.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/atomicWrite.hpp"
#include "dem/app/runFolder.hpp"
#include "dem/app/snapshotList.hpp"
#include "dem/coarse_graining/bondOrder.hpp"
#include "dem/coarse_graining/cylindricalGrid.hpp"
#include "dem/config/configReader.hpp"
#include "dem/io/runId.hpp"
#include "dem/io/snapshotFile.hpp"

namespace wetgran::dem::app {

namespace {

struct Tally {
  double count = 0.0, q6 = 0.0, solid = 0.0;
  void add(double q, bool s) {
    count += 1.0;
    q6 += q;
    solid += s ? 1.0 : 0.0;
  }
  double meanQ6() const { return count > 0 ? q6 / count : std::nan(""); }
  double solidFraction() const { return count > 0 ? solid / count : std::nan(""); }
};

}  // namespace

StructureSummary structureOfRun(const std::string& runFolder, const std::string& outPath,
                                std::ostream& out) {
  const RunFolder folder{runFolder};
  const RunConfig config = loadConfig(folder.config().string());
  const std::vector<SnapshotFile> files = listSnapshots(folder.snapshots());
  if (files.empty())
    throw std::runtime_error(folder.snapshots().string() + ": no snapshot_*.h5 files (output.snapshots off?)");
  const std::string runId = io::runIdOfConfigFile(folder.config().string());
  const cg::CylindricalGrid grid = cg::CylindricalGrid::fromConfig(config);
  std::vector<Tally> cells(grid.size());
  Tally all, bottom;
  const double bottomHeight = 4.0 * config.material.diameter;
  cg::BondOrderSettings settings;
  settings.sectorAngle = config.cell.sectorAngle.radians();
  for (const SnapshotFile& file : files) {
    if (!runId.empty())
      io::requireSameRun(file.path.string(), io::runIdOf(file.path.string()), folder.config().string(), runId);
    const Snapshot s = readSnapshot(file.path.string());
    const cg::BondOrder order = cg::bondOrder(s, settings);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.mobility[i] != Mobility::free || std::isnan(order.q6[i])) continue;
      const Vec3& x = s.position[i];
      all.add(order.q6[i], order.solidLike[i]);
      if (x.z() < bottomHeight) bottom.add(order.q6[i], order.solidLike[i]);
      if (const auto c = grid.locate(std::hypot(x.x(), x.y()), x.z())) cells[*c].add(order.q6[i], order.solidLike[i]);
    }
  }
  std::ostringstream csv;
  csv << std::setprecision(9) << "r,z,count,q6,solidLikeFraction\n";
  for (std::size_t c = 0; c < grid.size(); ++c) {
    csv << grid.centreR(grid.radialIndex(c)) << ',' << grid.centreZ(grid.verticalIndex(c)) << ','
        << cells[c].count / double(files.size()) << ',' << cells[c].meanQ6() << ','
        << cells[c].solidFraction() << '\n';
  }
  const std::string path = outPath.empty() ? (folder.root / "structure.csv").string() : outPath;
  common::writeTextAtomically(path, csv.str());
  StructureSummary sum{files.size(), all.meanQ6(), all.solidFraction(), bottom.meanQ6(), bottom.solidFraction()};
  out << std::setprecision(3) << "structure of " << files.size() << " snapshots: q6 = " << sum.q6
      << ", solid-like " << 100.0 * sum.solidLike << " % of the free particles; bottom layers (z < 4 d): q6 = "
      << sum.bottomQ6 << ", solid-like " << 100.0 * sum.bottomSolidLike
      << " % (an FCC crystal: q6 = 0.575, 100 % solid-like; amorphous: a few %) -> " << path << std::endl;
  return sum;
}

}  // namespace wetgran::dem::app
