#pragma once
// Atomic file output: every file wetgran-fit writes goes to a temporary file in the
// same folder first and is renamed over the target only when it is complete, so a
// crash or a full disk never leaves a half-written flowRule for a case to read.
#include <filesystem>
#include <string>

namespace wetgran::rheology {

// Writes `content` to `path` atomically (temp file + rename). Creates missing parent
// folders. Throws std::runtime_error naming the file on any failure.
void writeFileAtomically(const std::filesystem::path& path, const std::string& content);

}  // namespace wetgran::rheology
