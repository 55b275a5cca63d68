#pragma once
// The raw snapshots of a run folder in time order: RUN/snapshots/snapshot_STEP.h5.
// Anything else in the folder (e.g. a ".snapshot_....h5.partial-PID" left by a killed
// writer) is ignored.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace wetgran::dem::app {

struct SnapshotFile {
  std::int64_t step = 0;
  std::filesystem::path path;
};

// Sorted by step; empty if the folder does not exist.
std::vector<SnapshotFile> listSnapshots(const std::filesystem::path& folder);

}  // namespace wetgran::dem::app
