#pragma once
// Reads a run configuration from TOML (toml++) into RunConfig, validating every key
// against dem/config/configKeys and every consistency rule of dem/config/configRules:
// a syntax error, a wrong type, a missing required key, a value out of range, an
// inconsistent pair of values, an unknown key or table, or an unreadable base file
// throws ConfigError (one line per violated rule) with a message of the form
//   quick.toml:12: material.contact.friction_coefficient = -0.1 is out of range [0, 10]
// (file, line, key, allowed range; unknown keys come with the closest known key).
//
// A file may start from another one: `base = "quick.toml"` (a path relative to the
// file) reads that file first and lets this one override single keys, so a variant of
// a preset is a few lines long. Bases may chain; a cycle is an error.
#include <stdexcept>
#include <string>

#include "dem/config/parameters.hpp"

namespace wetgran::dem {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads `path` (and its bases), checks every key and every rule of
// dem/config/configRules, and returns the configuration: parsed once, checked once,
// converted once (units to SI, degrees to radians). sourceFile = path, sourceText =
// resolvedConfigText() of it (every key, no base), which reads back bit-identically.
RunConfig loadConfig(const std::string& path);

// Parses and checks `text` as if it were a file called `label` (bases are resolved
// relative to label's folder); sourceText = text, unchanged. `resume` uses it on the
// resolved text stored in a checkpoint.
RunConfig configFromText(const std::string& text, const std::string& label);

}  // namespace wetgran::dem
