#include "bench/peerBenchmark.hpp"

#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>

#include "bench/liggghtsData.hpp"
#include "bench/liggghtsRunner.hpp"
#include "bench/machine.hpp"
#include "bench/peerInput.hpp"
#include "bench/peerSlab.hpp"
#include "bench/slabSettle.hpp"
#include "dem/engine/demEngine.hpp"

namespace wetgran::bench {
namespace fs = std::filesystem;

namespace {

const char* kSettledData = "settled_10000.data";  // what in.settle writes and in.bench reads

// Where the benchmark starts each timed run: the sheared state after npre steps.
struct StartState {
  dem::Particles particles;
  std::vector<dem::PairHistory> histories;
  dem::DemListState list;
};

// The settled packing: LIGGGHTS' own (in.settle) where LIGGGHTS runs, so that both codes
// start from the very same particles; else wetgran settles the same slab itself.
std::string settlePacking(const PeerBenchOptions& o, bool haveLiggghts, std::ostream& progress) {
  const fs::path data = fs::path(o.workDir) / kSettledData;
  const fs::path origin = fs::path(o.workDir) / (std::string(kSettledData) + ".origin");
  if (fs::exists(data) && fs::exists(origin)) {
    std::ifstream in(origin);
    std::string who;
    std::getline(in, who);
    // A packing wetgran settled is replaced by LIGGGHTS' once LIGGGHTS is there.
    if (!(haveLiggghts && who.rfind("wetgran", 0) == 0)) return who + ", " + data.string();
  }
  std::string who;
  if (haveLiggghts) {
    progress << "[bench] settling the 10 000-particle slab with LIGGGHTS (in.settle, about a "
                "minute on a free core)\n";
    LiggghtsJob job;
    job.workDir = o.workDir;
    job.input = "in.settle";
    job.logFile = "log.settle";
    const LiggghtsLog log = runLiggghts(job);
    who = "LIGGGHTS in.settle (" + std::to_string(log.steps) + " + earlier steps)";
  } else {
    progress << "[bench] LIGGGHTS is not installed: settling the slab with wetgran instead "
                "(in.settle's box, particles and step counts)\n";
    who = "wetgran " + settleSlabWithWetgran(o.peerDir + "/in.settle", data.string(), progress);
  }
  std::ofstream(origin) << who << "\n";
  return who + ", " + data.string();
}

}  // namespace

PeerBenchResult runPeerBenchmark(const PeerBenchOptions& o, std::ostream& progress) {
  PeerBenchResult result;
  fs::create_directories(o.workDir);
  const char* kSystem = o.system.c_str();
  for (const char* input : {"in.settle", "in.bench", "in.bench_wet"})
    fs::copy_file(fs::path(o.peerDir) / input, fs::path(o.workDir) / input,
                  fs::copy_options::overwrite_existing);
  const bool haveLiggghts = o.withLiggghts && findExecutable("liggghts").has_value();
  if (!o.withLiggghts) result.liggghtsNote = "LIGGGHTS not run (--no-liggghts)";
  else if (!haveLiggghts)
    result.liggghtsNote = "LIGGGHTS not run: `liggghts` is not on PATH "
                          "(apt-get install liggghts; bench/run.sh does it)";
  result.packingSource = settlePacking(o, haveLiggghts, progress);

  const PeerParameters peer = readPeerParameters(o.workDir + "/" + o.input);
  const PeerPacking packing =
      replicateAlongX(readLiggghtsData(o.workDir + "/" + kSettledData), o.nrep);
  PeerSlab slab = makePeerSlab(packing, peer);
  const std::size_t n = slab.particles.size();
  SystemFigures& fig = result.figures;
  fig.system = kSystem;
  fig.particles = n;

  // Into the sheared state, untimed, on one thread (robust on a shared machine).
  progress << "[bench] wetgran: " << n << " particles, " << o.npre << " untimed steps\n";
  const std::size_t rss0 = residentBytes();
  StartState start;
  {
    dem::DemEngineSettings s = slab.settings;
    s.threads = 1;
    dem::DemEngine sys(s, std::move(slab.particles));
    sys.run(o.npre);
    fig.residentBytesPerParticle = double(residentBytes() - rss0) / double(n);
    fig.engineBytesPerParticle = double(sys.memoryBytes()) / double(n);
    fig.freeParticles = sys.freeParticleCount();
    start = {sys.particles(), sys.histories(), sys.listState()};
  }

  std::vector<ThroughputRow> wetgran, liggghts;
  for (int t : o.threads) {
    wetgran.push_back({kSystem, "wetgran", t, n, o.nbench, {}, {}});
    liggghts.push_back({kSystem, "LIGGGHTS", t, n, o.nbench, {}, {}});
  }
  LiggghtsLog lastLog;
  for (int rep = 0; rep < o.reps; ++rep) {
    for (std::size_t k = 0; k < o.threads.size(); ++k) {
      dem::DemEngineSettings s = slab.settings;
      s.threads = o.threads[k];
      dem::DemEngine sys(s, start.particles, start.histories, start.list);
      timeRun(wetgran[k], [&] { sys.run(o.nbench); });
      progress << "[bench] wetgran  " << o.threads[k] << " thread(s), run " << rep + 1 << ": "
               << wetgran[k].seconds.back() << " s\n";
      if (rep == 0 && k == 0) {
        // Measured at the end of a timed run, where LIGGGHTS' last thermo row is taken.
        fig.contactsPerFreeParticle =
            contactsPerFreeParticle(sys.particles().mobility, sys.contacts());
        fig.rebuildsPerRun = long(sys.rebuildCount());
      }
    }
    if (!haveLiggghts) continue;
    for (std::size_t k = 0; k < o.threads.size(); ++k) {
      LiggghtsJob job;
      job.workDir = o.workDir;
      job.input = o.input;
      job.processes = o.threads[k];
      job.logFile = "log." + o.input.substr(3) + ".np" + std::to_string(job.processes) + ".run" + std::to_string(rep + 1);
      job.variables = {{"nrep", std::to_string(o.nrep)},
                       {"npre", std::to_string(o.npre)},
                       {"nbench", std::to_string(o.nbench)}};
      const LiggghtsLog log = runLiggghts(job);
      if (log.atoms != long(n) || log.steps != o.nbench)
        throw std::runtime_error("LIGGGHTS ran " + std::to_string(log.steps) + " steps with " +
                                 std::to_string(log.atoms) + " atoms, expected " +
                                 std::to_string(o.nbench) + " with " + std::to_string(n));
      liggghts[k].seconds.push_back(log.loopSeconds);
      // CPU time of the timed loop where the samples caught its start, else a share of
      // the whole process' CPU time.
      liggghts[k].cpuSeconds.push_back(log.loopCpuSeconds >= 0
                                           ? log.loopCpuSeconds
                                           : log.cpuShare * log.loopSeconds * log.processes);
      progress << "[bench] LIGGGHTS " << o.threads[k] << " process(es), run " << rep + 1 << ": "
               << log.loopSeconds << " s\n";
      if (rep == 0 && k == 0) lastLog = log;
    }
  }
  if (haveLiggghts) {
    result.liggghtsRan = true;
    fig.liggghtsContactsPerParticle = lastLog.contactsPerParticle;
    fig.liggghtsBytesPerParticle =
        lastLog.memoryMbytesPerProcess * 1048576.0 * lastLog.processes / double(n);
    fig.liggghtsRebuilds = lastLog.neighbourBuilds;
  }
  result.rows = wetgran;
  result.rows.insert(result.rows.end(), liggghts.begin(), liggghts.end());
  return result;
}

}  // namespace wetgran::bench
