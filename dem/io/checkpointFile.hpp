#pragma once
// HDF5 checkpoints: the complete RheometerState (dem/experiments/splitBottom/rheometerState.hpp)
// plus the resolved configuration text that made it, so `wetgran-dem resume RUN`
// needs nothing but the file to continue the same trajectory bit for bit. Written
// atomically (common/atomicWrite): a kill -9 at any moment leaves either the previous
// checkpoint or the new one. Layout in docs/file-formats.md, "DEM run folder".
#include <string>

#include "dem/config/parameters.hpp"
#include "dem/experiments/splitBottom/rheometerState.hpp"

namespace wetgran::dem::io {

inline constexpr const char* checkpointFormat = "wetgran-dem-checkpoint";
inline constexpr int checkpointFormatVersion = 1;

struct Checkpoint {
  RheometerState state;
  std::string configText;  // RunConfig::sourceText of the run (resolved TOML)
  std::string version;     // wetgran version that wrote it
  std::string runId;       // the run's id (dem/io/runId.hpp); "" in files from before run ids
};

// Writes `state` and `config.sourceText` to `path`, replacing it atomically.
void writeCheckpoint(const std::string& path, const RheometerState& state, const RunConfig& config);

// Reads a checkpoint; throws std::runtime_error naming `path` if it is missing,
// truncated, of another format, or inconsistent.
Checkpoint readCheckpoint(const std::string& path);

}  // namespace wetgran::dem::io
