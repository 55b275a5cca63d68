#include "bench/projection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>

#include "dem/app/memoryEstimate.hpp"
#include "dem/config/configReader.hpp"

namespace wetgran::bench {

namespace {

std::string duration(double seconds) {
  char b[32];
  if (seconds < 90.0) std::snprintf(b, sizeof b, "%.0f s", seconds);
  else if (seconds < 5400.0) std::snprintf(b, sizeof b, "%.1f min", seconds / 60.0);
  else std::snprintf(b, sizeof b, "%.2f h", seconds / 3600.0);
  return b;
}

}  // namespace

void printProjections(std::ostream& out, const std::vector<std::string>& names, const std::string& casesDir,
                      const std::vector<MeasuredPreset>& measured, const std::vector<ThroughputRow>& rows,
                      const std::vector<int>& threads) {
  if (names.empty() || measured.empty()) return;
  const MeasuredPreset& largest = *std::max_element(
      measured.begin(), measured.end(),
      [](const MeasuredPreset& a, const MeasuredPreset& b) { return a.particles < b.particles; });
  out << "\nprojections: wall time of a preset's protocol on this machine (settle limit + shear "
         "duration at the rates above; the fill not counted)\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-26s %9s %10s %9s %8s %10s %11s  %s\n", "preset", "N", "simulated",
                "steps", "threads", "ns/p-step", "wall time", "from");
  out << line;
  for (const std::string& name : names) {
    const MeasuredPreset* own = nullptr;
    for (const MeasuredPreset& m : measured)
      if (m.name == name) own = &m;
    const MeasuredPreset& rate = own ? *own : largest;
    dem::RunConfig config;
    double particles = 0;
    std::string from;
    if (own) {
      config = own->config;
      particles = double(own->particles);
      from = "its own timed runs";
    } else {
      const std::string file = casesDir + "/" + name + ".toml";
      if (!std::ifstream(file)) {
        out << "  " << name << ": no " << file << "\n";
        continue;
      }
      config = dem::loadConfig(file);
      particles = double(largest.particles) * dem::app::estimatedParticleCount(config) /
                  dem::app::estimatedParticleCount(largest.config);
      from = largest.name + "'s rate and time step, N scaled by the estimates";
      const dem::MaterialParameters &a = config.material, &b = largest.config.material;
      if (a.diameter != b.diameter || a.density != b.density || a.contact.normal.stiffness != b.contact.normal.stiffness ||
          a.stiffnessKappa != b.stiffnessKappa)
        from += " (materials differ: the time step is not the same)";
    }
    const double simulated = config.protocol.maxSettleTime + config.protocol.shearDuration;
    const double steps = std::ceil(simulated / rate.timeStep);
    for (int t : threads) {
      const ThroughputRow* r = findRow(rows, rate.name, "wetgran", t);
      if (!r || r->seconds.empty()) continue;
      const double nsPerParticleStep = 1e9 * r->medianSeconds() / (double(r->particles) * double(r->steps));
      const double wall = 1e-9 * nsPerParticleStep * particles * steps;
      std::snprintf(line, sizeof line, "%-26s %9.3g %8.1f s %9.3g %8d %10.1f %11s  %s\n", name.c_str(),
                    particles, simulated, steps, t, nsPerParticleStep, duration(wall).c_str(), from.c_str());
      out << line;
    }
  }
}

}  // namespace wetgran::bench
