#pragma once
// Which run a file belongs to (issue 17 item 4). `wetgran-dem run` draws a random run
// id; config.toml (a comment line), checkpoint.h5, every snapshot and fields.h5 carry
// it (HDF5: attribute `runId` of /metadata), and `resume` keeps it. Resume and
// coarse-grain refuse a file whose id is not the run's, so a snapshot left from another
// run cannot enter the average. Files written before run ids existed carry none (""),
// which matches only another "" (docs/file-formats.md, "DEM run folder").
#include <string>

namespace wetgran::dem::io {

// The attribute of /metadata that holds the id.
inline constexpr const char* runIdAttribute = "runId";

// 32 hex digits (128 random bits from std::random_device).
std::string newRunId();

// The id stored in an HDF5 file of a run ("" if it has none); throws naming the file if
// it cannot be opened.
std::string runIdOf(const std::string& h5Path);

// config.toml's line that carries the id, and its reader ("" without such a line).
std::string runIdComment(const std::string& runId);
std::string runIdOfConfigFile(const std::string& configPath);

// Throws "<file>: belongs to run <id>, not to run <expected> of <reference> ..." unless
// the ids agree.
void requireSameRun(const std::string& file, const std::string& id, const std::string& reference,
                    const std::string& expected);

}  // namespace wetgran::dem::io
