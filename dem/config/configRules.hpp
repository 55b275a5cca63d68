#pragma once
// Every consistency rule of a RunConfig, in one place: the rules that involve more
// than one key, or a key and the physics it feeds (the single keys' types and ranges
// are in dem/config/configKeys). The reader applies them to every configuration it
// reads (loadConfig, configFromText), so `wetgran-dem check`, `run`, `resume` and
// `coarse-grain` refuse the same files, before anything is built.
//
//   cell      0 < r_i < r_s < r_o; the gap r_o - r_i holds a wall particle and the
//             largest free particle at each wall; fill height > 2 d_P; a periodic
//             sector is at most 180 deg (or 360, the full ring) and its arc at r_i
//             exceeds twice the interaction range (contact + bridge + skin)
//   material  polydispersity only with a polydisperse distribution; a wet material
//             states V_b and theta (paper 3.3)
//   protocol  time step at most t_c/10 (t_c of the lightest free particles, Eq. 8)
//   averaging start < end, end within the shear when on-line; cell sizes within the
//             gap and the grid height (dem/coarse_graining/cylindricalGrid)
//   output    first snapshot within the shear; every interval at least one time step
//
// Each violation names the file and line of the key to change, every key involved
// with its value and where it was set, and what is allowed.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "dem/config/parameters.hpp"

namespace wetgran::dem::config {

// Where a key was given (the file itself or one of its bases).
struct KeyOrigin {
  std::string file;
  std::size_t line = 0;
  std::string where() const { return file + ":" + std::to_string(line) + ": "; }
};

// The keys given, by dotted path; a key that is absent holds its default.
using KeyOrigins = std::map<std::string, KeyOrigin>;

struct RuleViolation {
  KeyOrigin origin;     // where to change it (the file's line 1 for a default)
  std::string key;      // the key to change
  std::string message;  // "quick.toml:12: cell.split_radius_mm = 120 (quick.toml:12) must be ..."
};

// All violations of `config`, read from `file` with its keys given at `origins`;
// empty when the configuration is consistent.
std::vector<RuleViolation> ruleViolations(const RunConfig& config, const KeyOrigins& origins,
                                          const std::string& file);

// The cell's rules alone (radii, gap, fill height, sector): what the split-bottom
// rheometer checks of a configuration made in code, which has not been read.
std::vector<RuleViolation> cellRuleViolations(const RunConfig& config, const std::string& file);

}  // namespace wetgran::dem::config
