#include "dem/app/snapshotList.hpp"

#include <algorithm>
#include <regex>

namespace wetgran::dem::app {

std::vector<SnapshotFile> listSnapshots(const std::filesystem::path& folder) {
  std::vector<SnapshotFile> files;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return files;
  static const std::regex name(R"(snapshot_([0-9]+)\.h5)");
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    std::smatch m;
    const std::string filename = entry.path().filename().string();
    if (entry.is_regular_file() && std::regex_match(filename, m, name)) {
      files.push_back(SnapshotFile{std::stoll(m[1].str()), entry.path()});
    }
  }
  std::sort(files.begin(), files.end(),
            [](const SnapshotFile& a, const SnapshotFile& b) { return a.step < b.step; });
  return files;
}

}  // namespace wetgran::dem::app
