#include "dem/coarse_graining/timeAverage.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace wetgran::dem::cg {

namespace {
void require(bool ok, const char* key, double value, const char* expected) {
  if (ok) return;
  std::ostringstream msg;
  msg << "coarse graining: " << key << " = " << value << " is not allowed (" << expected << ")";
  throw std::invalid_argument(msg.str());
}

const RunConfig& validated(const RunConfig& c) {
  const CoarseGrainingParameters& a = c.averaging;
  // Keys and units as in the TOML file (dem/config/configKeys.cpp).
  require(a.start >= 0.0, "averaging.start_s", a.start, "must be >= 0");
  require(a.end >= a.start, "averaging.end_s", a.end, "must be >= averaging.start_s");
  require(a.interval > 0.0, "averaging.interval_s", a.interval, "must be > 0");
  require(a.minParticles >= 0.0, "averaging.min_particles", a.minParticles, "must be >= 0");
  require(a.minStrainRate >= 0.0, "averaging.min_strain_rate_per_s", a.minStrainRate, "must be >= 0");
  require(a.wallExclusion >= 0.0, "averaging.wall_exclusion_mm", a.wallExclusion * 1e3, "must be >= 0");
  require(c.material.diameter > 0.0, "material.diameter_mm", c.material.diameter * 1e3, "must be > 0");
  require(c.material.density > 0.0, "material.density", c.material.density, "must be > 0 kg/m^3");
  return c;
}

// Sampling instants may be missed by up to this fraction of the interval (the engine
// reaches an instant only to within a time step).
constexpr double samplingTolerance = 0.01;
}  // namespace

TimeAverage::TimeAverage(const RunConfig& config)
    : config_(validated(config)),
      grid_(CylindricalGrid::fromConfig(config)),
      kernel_(Kernel::fromConfig(config)),
      sums_(grid_.size()),
      events_(grid_.size()),
      nextSample_(config.averaging.start) {}

bool TimeAverage::wouldSample(double t) const {
  const CoarseGrainingParameters& a = config_.averaging;
  const double tol = samplingTolerance * a.interval;
  return t >= nextSample_ - tol && t <= a.end + tol;
}

void TimeAverage::add(const Snapshot& s) {
  const bool sampled = wouldSample(s.shearTime);
  if (sampled) depositSnapshot(s, grid_, kernel_, sums_);  // throws before anything is counted
  events_.offer(s, samples_ > 0, sampled, grid_, kernel_);
  if (!sampled) return;
  // Simulated times, the clock of the snapshots and particles.pvd (docs/file-formats.md).
  if (samples_ == 0) {
    firstTime_ = s.time;
    shearStartTime_ = s.time - s.shearTime;
  }
  lastTime_ = s.time;
  ++samples_;
  const CoarseGrainingParameters& a = config_.averaging;
  const double k = std::floor((s.shearTime - a.start) / a.interval + samplingTolerance);
  nextSample_ = a.start + (k + 1.0) * a.interval;
}

Fields TimeAverage::evaluate() const {
  if (samples_ == 0) {
    std::ostringstream msg;
    msg << "coarse graining: no snapshot fell in the averaging window [" << config_.averaging.start << ", "
        << config_.averaging.end << "] s of shear time (averaging.start_s, averaging.end_s)";
    throw std::runtime_error(msg.str());
  }
  Fields f = deriveFields(sums_, samples_, grid_, config_);
  f.timeStart = firstTime_;
  f.timeEnd = lastTime_;
  f.shearStartTime = shearStartTime_;
  events_.deriveFields(f);
  return f;
}

}  // namespace wetgran::dem::cg
