// wetgran-bench: particle-steps per second in a dense, sheared state at 1 and 2 threads,
// contacts and memory per particle, for the LIGGGHTS peer slab (with LIGGGHTS run on
// the same packing where it is installed) and for the quick and quarter presets.
// What it measures and how to read it: docs/performance.md.
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "bench/benchReport.hpp"
#include "bench/liggghtsRunner.hpp"
#include "bench/machine.hpp"
#include "bench/peerBenchmark.hpp"
#include "bench/presetBenchmark.hpp"
#include "bench/projection.hpp"
#include "dem/interaction/pairForceKernel.hpp"
#include "common/version.hpp"

using namespace wetgran::bench;

namespace {

// The non-empty items of a comma-separated option.
std::vector<std::string> commaList(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<int> parseThreads(const std::string& list) {
  std::vector<int> out;
  for (const std::string& item : commaList(list)) {
    const int t = std::stoi(item);
    if (t < 1) throw CLI::ValidationError("--threads", "thread counts must be >= 1");
    out.push_back(t);
  }
  if (out.empty()) throw CLI::ValidationError("--threads", "give at least one thread count");
  return out;
}

void printHeader(const std::vector<int>& threads) {
  std::cout << "wetgran-bench " << wetgran::versionString() << "\n"
            << "  build: " << compiledInstructionSet() << "; this CPU offers "
            << cpuInstructionSet() << " (" << cpuModel() << ", " << logicalCpus()
            << " logical CPUs)\n"
            << "  pair-force kernel: " << wetgran::dem::pairKernelInstructionSet() << "\n"
            << "  load average at start: " << loadAverage1min()
            << ". The machine may be shared: timings are medians of interleaved runs, and\n"
            << "  ratios are formed from runs of this one invocation only.\n"
            << "  OpenMP wait policy: "
            << (std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : "default (spin, then sleep)")
            << (passiveWaiting() ? " (LIGGGHTS' mpirun: mpi_yield_when_idle 1)" : "") << "\n"
            << "  threads:";
  for (int t : threads) std::cout << " " << t;
  std::cout << " (wetgran: OpenMP threads; LIGGGHTS: MPI processes)\n\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"wetgran-bench: DEM throughput in a dense, sheared state (docs/performance.md)"};
  PeerBenchOptions peer;
  peer.peerDir = WETGRAN_SOURCE_DIR "/bench/peer";
  peer.workDir = WETGRAN_BINARY_DIR "/bench-work";
  PresetBenchOptions preset;
  preset.casesDir = WETGRAN_SOURCE_DIR "/cases/dem";
  std::string threadList = "1,2";
  std::string presets = "quick,quarter";
  std::string projected = "quick,quarter,paper";
  bool noLiggghts = false, noPeer = false, noWet = false;
  app.add_option("--peer-dir", peer.peerDir, "folder with the peer's in.settle and in.bench")
      ->capture_default_str();
  app.add_option("--work", peer.workDir,
                 "folder for LIGGGHTS' runs and the settled packing (outside the repository)")
      ->capture_default_str();
  app.add_option("--nrep", peer.nrep, "copies of the 10 000-particle slab along x (N = 10 000 nrep)")
      ->check(CLI::Range(1, 100))->capture_default_str();
  app.add_option("--npre", peer.npre, "untimed steps into the sheared state")
      ->check(CLI::Range(0, 10000000))->capture_default_str();
  app.add_option("--nbench", peer.nbench, "timed steps per run")
      ->check(CLI::Range(1, 10000000))->capture_default_str();
  app.add_option("--reps", peer.reps, "runs per code and thread count (medians are printed)")
      ->check(CLI::Range(1, 50))->capture_default_str();
  app.add_option("--threads", threadList, "comma-separated thread counts")->capture_default_str();
  app.add_flag("--no-liggghts", noLiggghts, "do not run LIGGGHTS even where it is installed");
  app.add_flag("--no-wet", noWet, "skip the wet peer slab (in.bench_wet: liquid bridges)");
  app.add_flag("--no-peer", noPeer, "skip the peer slab");
  app.add_option("--presets", presets, "comma-separated presets of cases/dem/ ('' for none)")
      ->capture_default_str();
  app.add_option("--project", projected,
                 "comma-separated presets whose protocol's wall time is projected from the timed "
                 "presets ('' for none)")
      ->capture_default_str();
  app.add_option("--cases", preset.casesDir, "folder of the presets")->capture_default_str();
  app.add_option("--preset-settle-s", preset.maxSettleTime,
                 "cap on a preset's settle time [s] (the preset's own if shorter)")
      ->check(CLI::Range(0.0, 100.0))->capture_default_str();
  app.add_option("--preset-steps", preset.steps, "timed steps per preset run")
      ->check(CLI::Range(1, 10000000))->capture_default_str();
  app.add_option("--preset-shear-steps", preset.shearSteps,
                 "untimed shear steps before the preset timings")
      ->check(CLI::Range(0, 10000000))->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    peer.threads = parseThreads(threadList);
    peer.withLiggghts = !noLiggghts;
    preset.threads = peer.threads;
    preset.reps = peer.reps;
    preset.workDir = peer.workDir;
    printHeader(peer.threads);

    std::vector<ThroughputRow> rows;
    std::vector<SystemFigures> figures;
    std::vector<std::string> notes;
    std::vector<MeasuredPreset> measured;
    std::vector<std::pair<std::string, PresetBenchResult>> presetResults;
    std::vector<PeerBenchOptions> peers;
    if (!noPeer) peers.push_back(peer);
    if (!noPeer && !noWet) {
      PeerBenchOptions wet = peer;
      wet.input = "in.bench_wet";
      wet.system = "peer slab wet";
      peers.push_back(wet);
    }
    for (const PeerBenchOptions& variant : peers) {
      const PeerBenchResult r = runPeerBenchmark(variant, std::cerr);
      rows.insert(rows.end(), r.rows.begin(), r.rows.end());
      figures.push_back(r.figures);
      notes.push_back(variant.system + " packing: " + r.packingSource);
      notes.push_back(variant.system + " (" + variant.input + "): " + std::to_string(peer.npre) + " untimed steps from the packing, then " +
                      std::to_string(peer.nbench) + " timed steps per run, " +
                      std::to_string(peer.reps) + " runs per code and thread count");
      if (!r.liggghtsRan) notes.push_back(r.liggghtsNote);
    }
    for (const std::string& name : commaList(presets)) {
      const std::string file = preset.casesDir + "/" + name + ".toml";
      if (!std::ifstream(file)) {
        notes.push_back(name + ": skipped, " + file + " does not exist");
        continue;
      }
      const PresetBenchResult r = runPresetBenchmark(name, preset, std::cerr);
      rows.insert(rows.end(), r.rows.begin(), r.rows.end());
      figures.push_back(r.figures);
      notes.push_back(name + ": " + r.note);
      measured.push_back({name, r.presetConfig, r.figures.particles, r.timeStep});
      presetResults.emplace_back(name, r);
    }

    std::cout << "particle-steps per second (all particles, glued ones included, as LIGGGHTS "
                 "counts them)\n";
    printThroughputTable(std::cout, rows);
    std::cout << "\nratios (same run)\n";
    for (const SystemFigures& f : figures) printRatios(std::cout, rows, f.system, peer.threads);
    printWetOverDry(std::cout, rows, "peer slab wet", "peer slab", peer.threads);
    std::cout << "\nper system\n";
    for (const SystemFigures& f : figures) printSystemFigures(std::cout, f);
    for (const auto& [name, r] : presetResults) printAveragingCost(std::cout, name, r);
    printProjections(std::cout, commaList(projected), preset.casesDir, measured, rows, peer.threads);
    std::cout << "\nnotes\n";
    for (const std::string& n : notes) std::cout << "  " << n << "\n";
  } catch (const std::exception& e) {
    std::cerr << "wetgran-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
