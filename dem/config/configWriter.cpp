#include "dem/config/configWriter.hpp"

#include <sstream>

#include "dem/config/configKeys.hpp"
#include "common/version.hpp"

namespace wetgran::dem {

namespace {

std::string tableOf(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

std::string leafOf(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

}  // namespace

std::string resolvedConfigText(const RunConfig& config) {
  using namespace config;
  std::ostringstream out;
  out << "# Resolved configuration (every key; units and allowed ranges in the comments),\n"
      << "# written by wetgran-dem " << versionString();
  if (!config.sourceFile.empty()) out << " from " << config.sourceFile;
  out << ".\n# Keys and their meaning: docs/configuration.md.\n";
  for (const std::string& table : configTables()) {
    bool header = false;
    for (const KeySpec& key : configKeys()) {
      if (tableOf(key.path) != table) continue;
      if (!header && !table.empty()) out << "\n[" << table << "]\n";
      header = true;
      out << leafOf(key.path) << " = " << formatValue(key, key.get(config)) << "  # ";
      if (!key.unit.empty()) out << key.unit << ", ";
      out << key.allowed() << "\n";
    }
  }
  return out.str();
}

RunConfig withResolvedText(RunConfig config) {
  config.sourceText = resolvedConfigText(config);
  return config;
}

std::string configReferenceTable() {
  using namespace config;
  std::ostringstream out;
  for (const std::string& table : configTables()) {
    bool header = false;
    for (const KeySpec& key : configKeys()) {
      if (tableOf(key.path) != table) continue;
      if (!header) {
        out << "\n### " << (table.empty() ? std::string("top level") : "[" + table + "]") << "\n\n"
            << "| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n";
        header = true;
      }
      std::string allowed = key.allowed();
      for (std::size_t p = allowed.find('|'); p != std::string::npos; p = allowed.find('|', p + 2)) {
        allowed.replace(p, 1, "\\|");
      }
      out << "| `" << leafOf(key.path) << "` | " << (key.unit.empty() ? "–" : key.unit) << " | `"
          << key.defaultText() << "` | " << allowed << " | " << key.description << " |\n";
    }
  }
  return out.str();
}

}  // namespace wetgran::dem
