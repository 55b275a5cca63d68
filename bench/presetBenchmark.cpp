#include "bench/presetBenchmark.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "bench/machine.hpp"
#include "dem/config/configReader.hpp"
#include "dem/config/configWriter.hpp"
#include "dem/io/checkpointFile.hpp"
#include "dem/experiments/splitBottom/splitBottomRheometer.hpp"

namespace wetgran::bench {

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Fill and settle (the settle capped at o.maxSettleTime), then o.shearSteps shear steps:
// the dense, sheared state the timings start from.
dem::RheometerState prepare(const std::string& name, const dem::RunConfig& config,
                             const PresetBenchOptions& o, std::string& note, std::ostream& progress) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  // One thread: on a shared machine a second thread more often waits than helps.
  dem::RunConfig one = config;
  one.threads = 1;
  dem::SplitBottomRheometer sim(one);
  progress << "[bench] " << name << ": " << sim.particleCount()
           << " particles; fill and settle (untimed)\n";
  while (sim.phase() != dem::Phase::shear && sim.phase() != dem::Phase::done) {
    sim.advance(5000);
    progress << "[bench] " << name << ": step " << sim.step() << ", t = " << sim.time()
             << " s, kinetic energy " << sim.kineticEnergy() << " J\n";
  }
  const std::int64_t settledAt = sim.step();
  const double settledTime = sim.time();
  for (long done = 0; done < o.shearSteps && sim.phase() == dem::Phase::shear;)
    done += long(sim.advance(o.shearSteps - done));
  if (sim.phase() != dem::Phase::shear)
    throw std::runtime_error(name + ": the shear phase ended before the timings could start "
                             "(shear duration shorter than --preset-shear-steps)");
  std::ostringstream m;
  m << "filled and settled in " << settledAt << " steps (t = " << settledTime
    << " s, settle capped at " << config.protocol.maxSettleTime << " s), then " << o.shearSteps
    << " untimed shear steps; " << std::chrono::duration<double>(Clock::now() - t0).count()
    << " s wall clock";
  note = m.str();
  return sim.captureState();
}

}  // namespace

PresetBenchResult runPresetBenchmark(const std::string& name, const PresetBenchOptions& o,
                                     std::ostream& progress) {
  PresetBenchResult result;
  dem::RunConfig config = dem::loadConfig(o.casesDir + "/" + name + ".toml");
  config.protocol.maxSettleTime = std::min(config.protocol.maxSettleTime, o.maxSettleTime);
  config.threads = o.threads.back();
  config = dem::withResolvedText(config);

  // The start state, from the cache where it was made by the same configuration.
  namespace fs = std::filesystem;
  fs::create_directories(o.workDir);
  const std::string cached = o.workDir + "/" + name + ".start.h5";
  const std::string keyFile = o.workDir + "/" + name + ".start.key";
  std::ostringstream key;
  key << config.sourceText << "\n# bench: shear_steps = " << o.shearSteps << "\n";
  dem::RheometerState start;
  std::string setupNote;
  const std::size_t rss0 = residentBytes();
  if (fs::exists(cached) && readText(keyFile) == key.str()) {
    start = dem::io::readCheckpoint(cached).state;
    setupNote = readText(cached + ".note") + " (made by an earlier invocation, " + cached + ")";
  } else {
    start = prepare(name, config, o, setupNote, progress);
    dem::io::writeCheckpoint(cached, start, config);
    std::ofstream(cached + ".note") << setupNote;
    std::ofstream(keyFile) << key.str();
  }
  dem::SplitBottomRheometer sim(config, start);
  SystemFigures& fig = result.figures;
  fig.system = name;
  fig.particles = sim.particleCount();
  fig.freeParticles = sim.freeParticleCount();
  fig.residentBytesPerParticle = double(residentBytes() - rss0) / double(fig.particles);
  fig.engineBytesPerParticle = -1;  // SplitBottomRheometer does not expose DemEngine::memoryBytes()
  {
    const dem::Snapshot snap = sim.snapshot();
    fig.contactsPerFreeParticle = contactsPerFreeParticle(snap.mobility, snap.contacts);
  }
  result.note = setupNote + "; " + std::to_string(o.steps) +
                " timed shear steps per run, each from that state";

  for (int t : o.threads) result.rows.push_back({name, "wetgran", t, fig.particles, o.steps, {}, {}});
  for (int rep = 0; rep < o.reps; ++rep)
    for (ThroughputRow& row : result.rows) {
      dem::RunConfig c = config;
      c.threads = row.threads;
      dem::SplitBottomRheometer s(c, start);
      std::int64_t taken = 0;
      timeRun(row, [&] { taken = s.advance(o.steps); });
      if (taken != o.steps)
        throw std::runtime_error(name + ": a timed run stopped after " + std::to_string(taken) +
                                 " of " + std::to_string(o.steps) + " steps (end of the shear phase)");
      progress << "[bench] " << name << " " << row.threads << " thread(s), run " << rep + 1
               << ": " << row.seconds.back() << " s\n";
    }
  return result;
}

}  // namespace wetgran::bench
