#include "dem/io/runId.hpp"

#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>

#include "common/hdf5File.hpp"

namespace wetgran::dem::io {

namespace {
constexpr const char* commentPrefix = "# wetgran-dem run id: ";
}  // namespace

std::string newRunId() {
  std::random_device source;
  std::string id;
  for (int k = 0; k < 4; ++k) {
    char word[9];
    std::snprintf(word, sizeof word, "%08x", static_cast<unsigned>(source()));
    id += word;
  }
  return id;
}

std::string runIdOf(const std::string& h5Path) {
  const common::Hdf5File file(h5Path, common::Hdf5File::Mode::read);
  if (!file.exists("/metadata") || !file.hasAttribute("/metadata", runIdAttribute)) return "";
  return file.textAttribute("/metadata", runIdAttribute);
}

std::string runIdComment(const std::string& runId) {
  return std::string(commentPrefix) + runId +
         " (written by `run`; resume and coarse-grain refuse files of other runs)\n";
}

std::string runIdOfConfigFile(const std::string& configPath) {
  std::ifstream in(configPath);
  const std::string prefix = commentPrefix;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) != 0) continue;
    const std::string rest = line.substr(prefix.size());
    return rest.substr(0, rest.find(' '));
  }
  return "";
}

void requireSameRun(const std::string& file, const std::string& id, const std::string& reference,
                    const std::string& expected) {
  if (id == expected) return;
  const auto shown = [](const std::string& x) { return x.empty() ? std::string("(none)") : x; };
  throw std::runtime_error(file + ": belongs to run " + shown(id) + ", not to run " + shown(expected) +
                           " of " + reference +
                           " (a file of another run; move it out of the run folder)");
}

}  // namespace wetgran::dem::io
