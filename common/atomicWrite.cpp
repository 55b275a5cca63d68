#include "common/atomicWrite.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace wetgran::common {

namespace fs = std::filesystem;

namespace {

void fsyncPath(const std::string& path, bool directory, const std::string& target) {
  const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) {
    throw std::runtime_error(target + ": cannot open '" + path + "' to flush it: " +
                             std::strerror(errno));
  }
  const int status = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  // Some file systems refuse fsync on folders (EINVAL); the rename is still atomic.
  if (status != 0 && !(directory && (error == EINVAL || error == EROFS))) {
    throw std::runtime_error(target + ": cannot flush '" + path + "' to disk: " +
                             std::strerror(error));
  }
}

void createFolderOf(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) return;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) {
    throw std::runtime_error(path + ": cannot create folder '" + folder.string() + "': " + ec.message());
  }
}

}  // namespace

std::string temporaryPathFor(const std::string& path) {
  const fs::path target(path);
  const std::string name = "." + target.filename().string() + ".partial-" +
                           std::to_string(static_cast<long>(::getpid()));
  return (target.parent_path() / name).string();
}

void commitTemporary(const std::string& temporary, const std::string& path) {
  fsyncPath(temporary, false, path);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot rename the finished temporary file into place: " +
                             std::strerror(error));
  }
  const fs::path folder = fs::path(path).parent_path();
  fsyncPath(folder.empty() ? std::string(".") : folder.string(), true, path);
}

void writeAtomically(const std::string& path,
                     const std::function<void(const std::string&)>& write,
                     MissingFolder missingFolder) {
  if (missingFolder == MissingFolder::create) createFolderOf(path);
  const std::string temporary = temporaryPathFor(path);
  try {
    write(temporary);
    commitTemporary(temporary, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(temporary, ec);
    throw;
  }
}

void writeTextAtomically(const std::string& path, const std::string& text,
                         MissingFolder missingFolder) {
  writeAtomically(
      path,
      [&](const std::string& temporary) {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.close();
        if (!out) throw std::runtime_error(path + ": cannot write (disk full or folder not writable?)");
      },
      missingFolder);
}

}  // namespace wetgran::common
