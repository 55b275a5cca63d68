#include "dem/app/memoryEstimate.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "dem/config/configReader.hpp"
#include "dem/experiments/splitBottom/splitBottomCell.hpp"

namespace wetgran::dem::app {

namespace {

constexpr double kPacking = 0.62;  // as the rheometer fills the cell (splitBottomRheometer.cpp)

std::string bytesText(double bytes) {
  char buffer[48];
  if (bytes >= 1e9) std::snprintf(buffer, sizeof buffer, "%.3g GB", bytes / 1e9);
  else std::snprintf(buffer, sizeof buffer, "%.3g MB", bytes / 1e6);
  return buffer;
}

// "8G", "512M", "1000000" -> bytes; nullopt if it is not a number with an optional suffix.
std::optional<double> parseBytes(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !(value >= 0.0)) return std::nullopt;
  const std::string suffix(end);
  const double unit = suffix.empty() ? 1.0 : suffix == "k" || suffix == "K" ? 1e3 : suffix == "M" ? 1e6
                      : suffix == "G" ? 1e9 : suffix == "T" ? 1e12 : -1.0;
  if (unit < 0.0) return std::nullopt;
  return value * unit;
}

}  // namespace

double estimatedParticleCount(const RunConfig& c) {
  const CellGeometry& cell = c.cell;
  const double d = c.material.diameter;
  // The walls' hexagonal rows (addRoughWalls); for the random bottom (about 0.70 grains
  // per d^2 against the rings' 1.15) an upper bound.
  const double row = 0.5 * std::sqrt(3.0) * d;
  const double angle = sectorAngle(cell);
  const double bottom = 0.5 * angle * (cell.outerRadius * cell.outerRadius - cell.innerRadius * cell.innerRadius);
  const double cylinders = angle * (cell.innerRadius + cell.outerRadius) * 2.0 * cell.fillHeight;
  const double walls = (bottom + cylinders) / (d * row);
  return static_cast<double>(fillParticleCount(cell, c.material, kPacking)) + walls;
}

double estimatedMemoryBytes(const RunConfig& c) { return estimatedParticleCount(c) * bytesPerParticle; }

std::optional<double> availableMemoryBytes() {
  if (const char* given = std::getenv("WETGRAN_MEMORY_AVAILABLE")) {
    const std::optional<double> bytes = parseBytes(given);
    if (!bytes) {
      throw std::runtime_error(std::string("WETGRAN_MEMORY_AVAILABLE = '") + given +
                               "' is not a size in bytes (e.g. 8000000000 or 8G)");
    }
    return bytes;
  }
  std::ifstream meminfo("/proc/meminfo");
  std::string key, unit;
  double kilobytes = 0.0;
  while (meminfo >> key >> kilobytes >> unit) {
    if (key == "MemAvailable:") return kilobytes * 1024.0;
  }
  return std::nullopt;
}

std::string memoryRefusal(const RunConfig& c, std::optional<double> available) {
  if (!available) return "";
  const double needed = estimatedMemoryBytes(c);
  if (needed <= *available) return "";
  std::ostringstream m;
  m.precision(3);
  m << c.sourceFile << ": run '" << c.name << "' needs about " << bytesText(needed) << " ("
    << estimatedParticleCount(c) << " particles x " << bytesPerParticle << " B), more than the "
    << bytesText(*available) << " available ("
    << (std::getenv("WETGRAN_MEMORY_AVAILABLE") ? "WETGRAN_MEMORY_AVAILABLE" : "MemAvailable in /proc/meminfo")
    << "): choose a narrower cell.sector_angle_deg, a lower cell.fill_height_mm or a smaller cell, or "
       "set WETGRAN_MEMORY_AVAILABLE (bytes, e.g. 64G) if more is available to the run";
  return m.str();
}

void requireMemoryFor(const RunConfig& c) {
  const std::string why = memoryRefusal(c, availableMemoryBytes());
  if (!why.empty()) throw ConfigError(why);
}

}  // namespace wetgran::dem::app
