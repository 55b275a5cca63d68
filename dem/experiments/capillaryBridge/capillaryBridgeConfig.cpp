#include "dem/experiments/capillaryBridge/capillaryBridgeConfig.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string_view>
#include <toml++/toml.h>
#include <vector>

#include "dem/config/configReader.hpp"

namespace wetgran::dem {

namespace {

struct NumberKey {
  const char* name;
  const char* unit;
  double toSI;
  double min, max;
  bool angle;  // [0, 90) instead of (min, max]
  const char* description;
  std::function<double&(CapillaryValidationSetup&)> field;
};

const std::vector<NumberKey>& numberKeys() {
  using S = CapillaryValidationSetup;
  static const std::vector<NumberKey> keys = {
      {"radius_mm", "mm", 1e-3, 0, 1000, false, "R, radius of both spheres", [](S& s) -> double& { return s.radius; }},
      {"surface_tension", "N/m", 1, 0, 1, false, "gamma", [](S& s) -> double& { return s.surfaceTension; }},
      {"contact_angle_deg", "degree", 1, 0, 90, true, "theta",
       [](S& s) -> double& { return s.contactAngle; }},
      {"separation_speed_mm_per_s", "mm/s", 1e-3, 0, 1e6, false, "speed at which the spheres are pulled apart",
       [](S& s) -> double& { return s.separationSpeed; }},
      {"time_step_s", "s", 1, 0, 1e-2, false, "time step", [](S& s) -> double& { return s.timeStep; }},
      {"end_gap_factor", "", 1, 1, 100, false, "run until the gap is this multiple of s_crit (Eq. 12)",
       [](S& s) -> double& { return s.endGapFactor; }},
  };
  return keys;
}

std::string range(double min, double max, bool angle) {
  char buffer[64];
  if (angle) {
    std::snprintf(buffer, sizeof buffer, "[%g, %g)", min, max);
  } else {
    std::snprintf(buffer, sizeof buffer, "(%g, %g]", min, max);
  }
  return buffer;
}

std::string where(const std::string& file, const toml::node& node) {
  return file + ":" + std::to_string(node.source().begin.line) + ": ";
}

double number(const std::string& file, const std::string& key, const toml::node& node,
              double min, double max, bool angle, const std::string& unit) {
  const auto* f = node.as_floating_point();
  const auto* i = node.as_integer();
  const std::string allowed = range(min, max, angle) + (unit.empty() ? "" : " " + unit);
  if (!f && !i) {
    throw ConfigError(where(file, node) + key + " has the wrong type: expected a number in " + allowed);
  }
  const double x = f ? f->get() : static_cast<double>(i->get());
  if (!(angle ? (x >= min && x < max) : (x > min && x <= max))) {
    std::ostringstream shown;
    shown << x;
    throw ConfigError(where(file, node) + key + " = " + shown.str() + " is out of range " + allowed);
  }
  return x;
}

}  // namespace

CapillaryValidationSetup loadCapillaryValidation(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& error) {
    const std::string d(error.description());
    if (d.find("File could not be opened") != std::string::npos) {
      throw ConfigError(path + ": no such configuration file");
    }
    throw ConfigError(path + ":" + std::to_string(error.source().begin.line) + ":" +
                      std::to_string(error.source().begin.column) + ": TOML syntax error: " + d);
  }
  CapillaryValidationSetup setup;
  std::vector<std::string> known = {"law", "bridge_volumes_nl", "row_interval_steps"};
  for (const NumberKey& k : numberKeys()) known.push_back(k.name);
  for (const auto& [name, node] : root) {
    if (name.str() == "name") continue;
    if (name.str() != "capillary_validation" || !node.is_table()) {
      throw ConfigError(path + ":" + std::to_string(name.source().begin.line) + ": unknown key '" +
                        std::string(name.str()) + "': this file holds name and [capillary_validation]");
    }
  }
  const toml::table* table = root["capillary_validation"].as_table();
  if (!table) return setup;
  for (const auto& [name, node] : *table) {
    const std::string_view keyName = name.str();  // C++17: a lambda cannot capture a structured binding (clang)
    const std::string key = "capillary_validation." + std::string(keyName);
    const auto numeric = std::find_if(numberKeys().begin(), numberKeys().end(),
                                      [&](const NumberKey& k) { return keyName == k.name; });
    if (numeric != numberKeys().end()) {
      const double value = number(path, key, node, numeric->min, numeric->max, numeric->angle, numeric->unit);
      // Degrees become radians here, once (theta_deg * pi / 180, the engine's form).
      numeric->field(setup) = numeric->angle ? value * M_PI / 180.0 : value * numeric->toSI;
    } else if (name.str() == "law") {
      const auto* s = node.as_string();
      const std::string law = s ? s->get() : "";
      if (law == "willett_simple") {
        setup.law = CapillaryLaw::willettSimple;
      } else if (law == "willett_full") {
        setup.law = CapillaryLaw::willettFull;
      } else {
        throw ConfigError(where(path, node) + key +
                          " is not allowed: one of \"willett_simple\", \"willett_full\"");
      }
    } else if (name.str() == "bridge_volumes_nl") {
      const auto* array = node.as_array();
      if (!array || array->empty()) {
        throw ConfigError(where(path, node) + key +
                          " has the wrong type: expected a list of volumes in (0, 1e+06] nl, e.g. [13.6, 31.3, 74.2]");
      }
      setup.bridgeVolumes.clear();
      for (const toml::node& v : *array) {
        setup.bridgeVolumes.push_back(number(path, key, v, 0, 1e6, false, "nl") * 1e-12);
      }
    } else if (name.str() == "row_interval_steps") {
      const auto* i = node.as_integer();
      if (!i || i->get() < 1 || i->get() > 1000000000) {
        throw ConfigError(where(path, node) + key + " must be an integer in [1, 1e+09]");
      }
      setup.rowInterval = static_cast<int>(i->get());
    } else {
      std::string closest = known.front();
      std::size_t best = std::string::npos;
      for (const std::string& k : known) {
        std::size_t common = 0;
        while (common < k.size() && common < name.str().size() && k[common] == name.str()[common]) ++common;
        if (best == std::string::npos || common > best) {
          best = common;
          closest = k;
        }
      }
      throw ConfigError(path + ":" + std::to_string(name.source().begin.line) + ": unknown key '" +
                        key + "'; did you mean 'capillary_validation." + closest + "'?");
    }
  }
  return setup;
}

std::string capillaryValidationReferenceTable() {
  std::ostringstream out;
  const CapillaryValidationSetup defaults;
  out << "\n### [capillary_validation]\n\n"
      << "| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n"
      << "| `law` | – | `\"willett_simple\"` | one of \"willett_simple\", \"willett_full\" | bridge force law |\n"
      << "| `bridge_volumes_nl` | nl | `[13.6, 31.3, 74.2]` | each in (0, 1e+06] | V_b, one separation per volume |\n";
  for (const NumberKey& k : numberKeys()) {
    CapillaryValidationSetup copy = defaults;
    out << "| `" << k.name << "` | " << (*k.unit ? k.unit : "–") << " | `" << (k.angle ? k.field(copy) * 180.0 / M_PI : k.field(copy) / k.toSI)
        << "` | " << range(k.min, k.max, k.angle) << " | " << k.description << " |\n";
  }
  out << "| `row_interval_steps` | steps | `" << defaults.rowInterval
      << "` | [1, 1e+09] | steps between CSV rows |\n";
  return out.str();
}

}  // namespace wetgran::dem
