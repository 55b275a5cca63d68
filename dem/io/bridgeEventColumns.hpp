#pragma once
// The liquid-bridge events of an interval (dem/core/bridgeEvent.hpp) in an HDF5 file:
// group /bridgeEvents with attribute `since` and one row per event, the same in
// snapshots (the events since the previous snapshot file) and checkpoints (those since
// the last snapshot file, not yet in any). Layout in docs/file-formats.md.
#include <string>

#include "common/hdf5File.hpp"
#include "dem/core/bridgeEvent.hpp"

namespace wetgran::dem::io {

inline constexpr char bridgeEventsGroup[] = "/bridgeEvents";

// Writes nothing if the log was not recorded (no one counted: no group at all).
void writeBridgeEvents(common::Hdf5File& file, const BridgeEventLog& log);

// A file without the group gives a log with recorded = false (older files, or none
// counted). Throws std::runtime_error naming the file and the dataset if the rows
// disagree in length, a value is not finite, a kind is unknown or an event lies before
// `since` or after `until` (the file's own time).
BridgeEventLog readBridgeEvents(const common::Hdf5File& file, double until);

}  // namespace wetgran::dem::io
