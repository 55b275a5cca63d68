#pragma once
// The one list of every TOML key a run configuration may hold: its dotted path, type,
// unit, allowed range, meaning, and where it lives in RunConfig. The reader validates
// against it, the writer prints the resolved configuration from it, and
// `wetgran-dem keys` prints docs/configuration.md's reference table from it, so the
// three cannot drift apart.
#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "dem/config/parameters.hpp"

namespace wetgran::dem::config {

enum class KeyType { real, integer, boolean, text, choice };

// A key's value as held in the file's own units (e.g. mm, nl, degrees).
using KeyValue = std::variant<double, std::int64_t, bool, std::string>;

struct KeySpec {
  std::string path;         // "material.contact.friction_coefficient"
  KeyType type = KeyType::real;
  std::string unit;         // as written in the file: "mm", "N/m", "" for none
  double toSI = 1.0;        // SI value = file value * toSI (real keys)
  double min = 0.0;         // allowed range (real and integer keys)
  double max = 0.0;
  bool minOpen = false;     // (min, ...] rather than [min, ...]
  bool maxOpen = false;
  std::vector<std::string> choices;  // choice keys
  bool required = false;    // must be present (in the file or a base file)
  std::string description;
  std::function<void(RunConfig&, const KeyValue&)> set;  // value in file units
  std::function<KeyValue(const RunConfig&)> get;         // value in file units

  // "[0, 10]", "(0, 360]", "one of \"none\", \"willett_simple\"", "true or false".
  std::string allowed() const;
  // "a number", "an integer", "true or false", "a text", "one of ...".
  std::string typeName() const;
  // The key's value in a default RunConfig, as TOML text.
  std::string defaultText() const;
};

// All keys, table by table in the order the writer prints them.
const std::vector<KeySpec>& configKeys();

// The tables that may appear ("material", "material.contact", ...); "" is the top level.
const std::vector<std::string>& configTables();

// A key by dotted path, or nullptr.
const KeySpec* findKey(const std::string& path);

// TOML text of a value in the key's own type ("2", "0.01", "true", "\"quick\"").
std::string formatValue(const KeySpec& key, const KeyValue& value);

}  // namespace wetgran::dem::config
