#pragma once
// The memory a run needs, estimated before anything is built, and the machine's: a
// configuration that does not fit is refused up front by `check`, `run` and `resume`
// (exit 2, with the estimate), not by std::bad_alloc in the middle of the fill.
//
//   estimate  = (free particles + wall particles) x bytesPerParticle
//   available = MemAvailable of /proc/meminfo, or WETGRAN_MEMORY_AVAILABLE (bytes, with
//               an optional k, M, G or T suffix) where set: a user who knows better (a
//               batch system's limit, swap) overrides it; tests inject a small one.
#include <cstdint>
#include <optional>
#include <string>

#include "dem/config/parameters.hpp"

namespace wetgran::dem::app {

// Bytes per particle, measured: the engine's own count (DemEngine::memoryBytes(): particle
// arrays, neighbour list and the list kept from the previous rebuild for the carry,
// histories) is 356 B per particle on the dry peer slab and 396 B on the wet one (bridges
// outlive contacts: more pairs; `wetgran-bench --nrep 1 --presets ''`, 2026-12-21), plus the
// list's slack and the output buffers.
inline constexpr double bytesPerParticle = 450.0;

// Free particles (as the cell fills them) and the glued wall particles (rings of the
// bottom and both cylinders, up to twice the fill height) of `config`.
double estimatedParticleCount(const RunConfig& config);
double estimatedMemoryBytes(const RunConfig& config);

// The memory available to the run [bytes]: WETGRAN_MEMORY_AVAILABLE, else MemAvailable;
// nullopt if neither can be read (then nothing is refused).
std::optional<double> availableMemoryBytes();

// Why `config` does not fit into `available` bytes ("" if it does or available is unknown).
std::string memoryRefusal(const RunConfig& config, std::optional<double> available);

// Throws dem::ConfigError with memoryRefusal(config, availableMemoryBytes()) if not empty.
void requireMemoryFor(const RunConfig& config);

}  // namespace wetgran::dem::app
