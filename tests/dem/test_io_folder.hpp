#pragma once
// A fresh, empty scratch folder per test (under the system temp folder, named after
// the test and the process, so parallel ctest runs do not collide).
#include <unistd.h>

#include <filesystem>
#include <string>

namespace wetgran::dem::testing {

inline std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("wetgran_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

}  // namespace wetgran::dem::testing
