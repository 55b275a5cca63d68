#pragma once
// Per-snapshot raw data for the micro-macro transition (paper 4.1): one HDF5 file per
// instant with the particles (positions, velocities, radii, ...) and every interacting
// pair (total and capillary force, branch vectors, overlap). Layout in
// docs/file-formats.md, "DEM run folder". Written atomically (common/atomicWrite).
#include <string>

#include "dem/config/parameters.hpp"
#include "dem/core/snapshot.hpp"

namespace wetgran::dem::io {

// Format tag and version stored in the file's root attributes.
inline constexpr const char* snapshotFormat = "wetgran-dem-snapshot";
// 2: /contacts/image and /metadata runId (version 1 files are still read).
inline constexpr int snapshotFormatVersion = 2;

// Writes `snapshot` to `path` (replacing it atomically), with the run's configuration
// text, the code version and the particle diameter and density as metadata.
void writeSnapshot(const std::string& path, const Snapshot& snapshot, const RunConfig& config);

// Reads a file written by writeSnapshot. Throws std::runtime_error naming `path` if the
// file is missing, truncated, not a snapshot, or its arrays disagree in length.
Snapshot readSnapshot(const std::string& path);

// The periodic image of j that contact `c` touches: -1, 0 or +1 sector rotations about
// z (i touches Rz(image * sectorAngle) x_j; 0 in a full ring). Stored per contact as
// /contacts/image, since j's position and branch vector stay in j's own frame.
int contactImage(const Snapshot& snapshot, const ContactRecord& c, double sectorAngle);

}  // namespace wetgran::dem::io

namespace wetgran::dem {
using io::readSnapshot;
using io::writeSnapshot;
}  // namespace wetgran::dem
