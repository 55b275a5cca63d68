#include "dem/io/bridgeEventColumns.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "dem/io/stateChecks.hpp"

namespace wetgran::dem::io {

namespace {
const std::string timeName = std::string(bridgeEventsGroup) + "/time";
const std::string centreName = std::string(bridgeEventsGroup) + "/centre";
const std::string kindName = std::string(bridgeEventsGroup) + "/kind";

[[noreturn]] void refuse(const common::Hdf5File& file, const std::string& what) {
  throw std::runtime_error(file.path() + ": " + what + " (damaged, or not written by a run)");
}
}  // namespace

void writeBridgeEvents(common::Hdf5File& file, const BridgeEventLog& log) {
  if (!log.recorded) return;
  std::vector<double> time;
  std::vector<Vec3> centre;
  std::vector<std::uint8_t> kind;
  for (const BridgeEvent& e : log.events) {
    time.push_back(e.time);
    centre.push_back(e.centre);
    kind.push_back(static_cast<std::uint8_t>(e.kind));
  }
  file.createGroup(bridgeEventsGroup);
  file.setAttribute(bridgeEventsGroup, "since", log.since);
  file.write(timeName, time);
  file.write(centreName, centre);
  file.write(kindName, kind);
}

BridgeEventLog readBridgeEvents(const common::Hdf5File& file, double until) {
  BridgeEventLog log;
  if (!file.exists(bridgeEventsGroup)) return log;
  log.recorded = true;
  log.since = file.doubleAttribute(bridgeEventsGroup, "since");
  requireFinite(file.path(), std::string(bridgeEventsGroup) + " attribute 'since'", log.since);
  const std::vector<double> time = file.readDoubles(timeName);
  const std::vector<Vec3> centre = file.readVec3(centreName);
  const std::vector<std::uint8_t> kind = file.readUint8(kindName);
  if (centre.size() != time.size() || kind.size() != time.size()) {
    refuse(file, "the datasets of " + std::string(bridgeEventsGroup) + " differ in length (" +
                     std::to_string(time.size()) + ", " + std::to_string(centre.size()) + ", " +
                     std::to_string(kind.size()) + " rows)");
  }
  for (std::size_t k = 0; k < time.size(); ++k) {
    const std::string row = ", row " + std::to_string(k);
    requireFinite(file.path(), "dataset '" + centreName + "'" + row,
                  centre[k].x() + centre[k].y() + centre[k].z());
    // Events of the interval (since, until]; the file's own time is its end.
    if (!(time[k] > log.since && time[k] <= until)) {
      refuse(file, "dataset '" + timeName + "'" + row + " is " + std::to_string(time[k]) +
                       " s, outside the interval (" + std::to_string(log.since) + ", " +
                       std::to_string(until) + "] s it covers");
    }
    if (kind[k] != static_cast<std::uint8_t>(BridgeEventKind::formed) &&
        kind[k] != static_cast<std::uint8_t>(BridgeEventKind::ruptured)) {
      refuse(file, "dataset '" + kindName + "'" + row + " is " + std::to_string(int(kind[k])) +
                       ", expected 1 (formed) or 2 (ruptured)");
    }
    log.events.push_back(BridgeEvent{time[k], centre[k], static_cast<BridgeEventKind>(kind[k])});
  }
  return log;
}

}  // namespace wetgran::dem::io
