#pragma once
// The layout of a run folder (`wetgran-dem run CONFIG --out RUN`), in one place;
// documented in docs/file-formats.md, "DEM run folder".
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace wetgran::dem::app {

struct RunFolder {
  std::filesystem::path root;

  std::filesystem::path config() const { return root / "config.toml"; }
  std::filesystem::path checkpoint() const { return root / "checkpoint.h5"; }
  std::filesystem::path log() const { return root / "run.log"; }
  std::filesystem::path fields() const { return root / "fields.h5"; }
  std::filesystem::path snapshots() const { return root / "snapshots"; }
  std::filesystem::path snapshot(std::int64_t step) const {
    char name[48];
    std::snprintf(name, sizeof name, "snapshot_%012lld.h5", static_cast<long long>(step));
    return snapshots() / name;
  }
};

}  // namespace wetgran::dem::app
