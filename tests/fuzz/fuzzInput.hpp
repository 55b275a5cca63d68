#pragma once
// What the fuzz targets share: the readers take a file name, so each input is written
// to one temporary file per process (replaced at every call, removed at exit), and
// the verdict — a reader may refuse an input with a std::exception (the commands
// turn it into a message and exit 1), anything else is a finding: a crash, a
// sanitizer report, a hang, a foreign exception type (the fuzzer aborts on it).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace wetgran::fuzz {

class InputFile {
 public:
  explicit InputFile(const std::string& suffix)
      : path_(std::filesystem::temp_directory_path() /
              ("wetgran-fuzz-" + std::to_string(::getpid()) + suffix)) {}
  ~InputFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  // Replaces the file's content with the input's bytes.
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path_;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace wetgran::fuzz
