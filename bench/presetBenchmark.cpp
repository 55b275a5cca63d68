#include "bench/presetBenchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "bench/machine.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "dem/io/snapshotFile.hpp"
#include "dem/config/configReader.hpp"
#include "dem/config/configWriter.hpp"
#include "dem/io/checkpointFile.hpp"
#include "dem/experiments/splitBottom/splitBottomRheometer.hpp"

namespace wetgran::bench {

namespace {

template <class F>
double secondsOf(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One sampling instant of the on-line average as the run does it (dem/app/runLoop.cpp,
// emitShearEvents): the snapshot, the snapshot file, the addition to a time average
// whose window starts now (so that it samples), each timed `reps` times.
void timeAveraging(dem::SplitBottomRheometer& sim, const dem::RunConfig& config, const std::string& file,
                   int reps, PresetBenchResult& r) {
  std::vector<double> snap, add, write;
  for (int k = 0; k < reps; ++k) {
    dem::Snapshot s;
    snap.push_back(secondsOf([&] { s = sim.snapshot(); }));
    write.push_back(secondsOf([&] { dem::io::writeSnapshot(file, s, config); }));
    dem::RunConfig c = config;
    c.averaging.start = 0.0;
    c.averaging.end = 1e9;
    dem::cg::TimeAverage average(c);
    add.push_back(secondsOf([&] { average.add(s); }));
    if (average.sampleCount() != 1) throw std::logic_error("the bench's time average took no sample");
  }
  std::filesystem::remove(file);
  r.snapshotSeconds = median(snap);
  r.averageAddSeconds = median(add);
  r.snapshotFileSeconds = median(write);
  r.stepsPerSample = long(std::llround(config.averaging.interval / sim.timeStep()));
}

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
  result.presetConfig = config;
  config.protocol.maxSettleTime = std::min(config.protocol.maxSettleTime, o.maxSettleTime);
  config.threads = o.threads.back();
  config = dem::withResolvedText(config);

  // The start state, from the cache where it was made by the same configuration.
  namespace fs = std::filesystem;
  fs::create_directories(o.workDir);
  // A preset in a subfolder of the cases (validation/paper-sector30) is cached flat.
  std::string flat = name;
  std::replace(flat.begin(), flat.end(), '/', '-');
  const std::string cached = o.workDir + "/" + flat + ".start.h5";
  const std::string keyFile = o.workDir + "/" + flat + ".start.key";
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
  result.timeStep = sim.timeStep();
  result.note = setupNote + "; " + std::to_string(o.steps) +
                " timed shear steps per run, each from that state";

  for (int t : o.threads) result.rows.push_back({name, "wetgran", t, fig.particles, o.steps, {}, {}});
  for (int rep = 0; rep < o.reps; ++rep)
    for (ThroughputRow& row : result.rows) {
      dem::RunConfig c = config;
      c.threads = row.threads;
      dem::SplitBottomRheometer s(c, start);
      std::int64_t taken = 0;
      const std::size_t rebuilds0 = s.listRebuilds();
      timeRun(row, [&] { taken = s.advance(o.steps); });
      fig.rebuildsPerRun = long(s.listRebuilds() - rebuilds0);
      if (taken != o.steps)
        throw std::runtime_error(name + ": a timed run stopped after " + std::to_string(taken) +
                                 " of " + std::to_string(o.steps) + " steps (end of the shear phase)");
      progress << "[bench] " << name << " " << row.threads << " thread(s), run " << rep + 1
               << ": " << row.seconds.back() << " s\n";
    }
  {
    dem::RunConfig c = config;
    c.threads = 1;
    dem::SplitBottomRheometer s(c, start);
    timeAveraging(s, c, o.workDir + "/" + flat + ".bench-snapshot.h5", std::max(3, o.reps), result);
    for (const ThroughputRow& row : result.rows)
      if (row.threads == 1 && !row.seconds.empty()) result.stepSeconds = row.medianSeconds() / double(row.steps);
  }
  return result;
}

void printAveragingCost(std::ostream& out, const std::string& name, const PresetBenchResult& r) {
  if (!(r.stepSeconds > 0.0) || r.stepsPerSample <= 0) return;
  const double interval = r.stepSeconds * double(r.stepsPerSample);
  const double averaging = r.snapshotSeconds + r.averageAddSeconds;
  char line[320];
  std::snprintf(line, sizeof line,
                "  %s: on-line averaging, a sample every %ld steps (averaging.interval): snapshot %.2f ms + "
                "time average %.2f ms = %.2f %% of the interval's steps at 1 thread (%.0f ms); the snapshot "
                "file %.2f ms more (%.2f %%)\n",
                name.c_str(), r.stepsPerSample, 1e3 * r.snapshotSeconds, 1e3 * r.averageAddSeconds,
                100.0 * averaging / interval, 1e3 * interval, 1e3 * r.snapshotFileSeconds,
                100.0 * r.snapshotFileSeconds / interval);
  out << line;
}

}  // namespace wetgran::bench
