// wetgran-foam-bench: time per viscosity update (viscosityModel::correct(), as interFoam
// calls it for the sand phase every time step) of the core-box case's flow rules on that
// case's own mesh, each beside OpenFOAM's built-in powerLaw measured in the same run.
// What it measures and how to read it: docs/performance.md, "OpenFOAM viscosity models".
#include <CLI/CLI.hpp>
#include <malloc.h>

#include <cstdint>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "fvCFD.H"
#include "foamVersion.H"
#include "viscosityModel.H"
#include "muI.H"

#include "bench/foam/coreBoxMesh.hpp"
#include "bench/foam/flowState.hpp"
#include "bench/foam/viscosityTiming.hpp"
#include "bench/machine.hpp"
#include "common/version.hpp"

using namespace wetgran::bench;

namespace {

std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::uint64_t fieldBits(const Foam::volScalarField& f) {
  std::uint64_t h = hashDoubles(f.primitiveField().cdata(), std::size_t(f.size()), 0xcbf29ce484222325ull);
  forAll(f.boundaryField(), patchi) {
    const Foam::scalarField& pf = f.boundaryField()[patchi];
    h = hashDoubles(pf.cdata(), std::size_t(pf.size()), h);
  }
  return h;
}

std::string fixed(double v, int precision) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

// The ratio of each run to the baseline's run of the same repetition, then the median:
// load that drifts between repetitions cancels.
double pairedRatio(const std::vector<double>& runs, const std::vector<double>& baseRuns) {
  std::vector<double> ratios;
  for (std::size_t r = 0; r < runs.size(); ++r) ratios.push_back(runs[r] / baseRuns[r]);
  return median(ratios);
}

void printTable(const std::vector<TimedEntry>& entries, const std::vector<EntryTiming>& t,
                std::size_t baseline, Foam::label nCells) {
  std::cout << std::left << std::setw(34) << "rule" << std::setw(18) << "model" << std::right
            << std::setw(9) << "wall us" << std::setw(8) << "ratio" << std::setw(9) << "CPU us"
            << std::setw(8) << "ratio" << std::setw(9) << "ns/cell" << std::setw(7) << "share"
            << "  runs, wall [us]\n";
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const double cpuUs = median(t[e].cpuUsPerUpdate);
    std::cout << std::left << std::setw(34) << entries[e].label << std::setw(18) << entries[e].model
              << std::right << std::setw(9) << fixed(median(t[e].usPerUpdate), 1) << std::setw(8)
              << fixed(pairedRatio(t[e].usPerUpdate, t[baseline].usPerUpdate), 3) << std::setw(9)
              << fixed(cpuUs, 1) << std::setw(8)
              << fixed(pairedRatio(t[e].cpuUsPerUpdate, t[baseline].cpuUsPerUpdate), 3)
              << std::setw(9) << fixed(1e3 * cpuUs / double(nCells), 1) << std::setw(7)
              << fixed(median(t[e].cpuShare), 2) << " ";
    for (double r : t[e].usPerUpdate) std::cout << " " << fixed(r, 0);
    std::cout << "\n";
  }
  std::cout << "  wall us, CPU us: median time per update, by the clock and in CPU time; ratio: the\n"
               "  median over the runs of the run's time over the baseline's in the same repetition;\n"
               "  ns/cell: CPU time per cell; share: CPU time / wall time (below 1: others had the core)\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"wetgran-foam-bench: time per viscosity update of the core-box flow rules "
               "(docs/performance.md)"};
  std::string caseDir = WETGRAN_SOURCE_DIR "/cases/coreBoxFilling";
  std::string rules = "muI-cohesion,powerLaw-F35-resin1-4kPa,openfoamPowerLaw-F35-resin1-4kPa";
  std::string baselineRule = "openfoamPowerLaw-F35-resin1-4kPa";
  double cellSize = 0;
  int updates = 200, reps = 7;
  bool keep = false, defaultMalloc = false;
  app.add_option("--case", caseDir, "the core-box case (its mesh script and flow rules)")
      ->capture_default_str();
  app.add_option("--cell-size", cellSize, "cell size [mm]; 0: the case's cellSize")
      ->check(CLI::Range(0.0, 50.0))->capture_default_str();
  app.add_option("--rules", rules, "comma-separated flow rules of the case's constant/flowRules")
      ->capture_default_str();
  app.add_option("--baseline", baselineRule, "the rule every ratio is formed with (one of --rules)")
      ->capture_default_str();
  app.add_option("--updates", updates, "timed updates per run (each on a new instant of the flow)")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--reps", reps, "runs per rule, interleaved (medians are printed)")
      ->check(CLI::Range(1, 100))->capture_default_str();
  app.add_flag("--keep", keep, "keep the temporary case folder (its path is printed)");
  app.add_flag("--default-malloc", defaultMalloc,
               "leave glibc's malloc thresholds as they are (see docs/performance.md)");
  CLI11_PARSE(app, argc, argv);

  // A field of grad U (9 doubles a cell, 340 kB on the 1 mm mesh) is over glibc's
  // initial mmap threshold, and freed memory at the top of the heap is given back
  // (trimmed): whether an update's temporaries are fresh pages, faulted in and zeroed
  // by the kernel, then depends on the heap's history, not on the model, and the same
  // update took 0.4 or 4 ms. Fixed thresholds keep the freed fields in the heap, so
  // that the timing is of the models' work and every run starts alike.
  if (!defaultMalloc) {
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
  }

  Foam::FatalError.throwExceptions();
  Foam::FatalIOError.throwExceptions();
  try {
    const std::vector<std::string> ruleNames = splitList(rules);
    std::size_t baseline = ruleNames.size();
    for (std::size_t i = 0; i < ruleNames.size(); ++i)
      if (ruleNames[i] == baselineRule) baseline = i;
    if (baseline == ruleNames.size())
      throw std::runtime_error("--baseline " + baselineRule + " is not one of --rules " + rules);

    const double loadStart = loadAverage1min();
    CoreBoxMesh box(caseDir, cellSize, keep);
    Foam::fvMesh& mesh = box.mesh();
    FlowState flow(mesh, updates);

    // Constructed as interFoam's mixture constructs the sand phase's model.
    std::vector<Foam::autoPtr<Foam::viscosityModel>> models;
    std::vector<TimedEntry> entries;
    for (const std::string& rule : ruleNames) {
      models.push_back(Foam::viscosityModel::New("nu." + rule, box.phaseDictForRule(rule),
                                                 flow.U(), flow.phi()));
      Foam::viscosityModel& m = *models.back();
      entries.push_back({rule, m.type(), [&m] { m.correct(); },
                         [&m] { return fieldBits(m.nu()()); }});
    }
    // What every model pays before its law: OpenFOAM's strain rate of U, alone.
    Foam::volScalarField strainRate(models[baseline]->strainRate());
    const Foam::viscosityModel& base = *models[baseline];
    entries.push_back({"(strain rate alone)", "strainRate()",
                       [&] { strainRate = base.strainRate(); },
                       [&] { return fieldBits(strainRate); }});

    std::cout << "wetgran-foam-bench " << wetgran::versionString() << "\n"
              << "  viscosityModel::correct() of the core-box flow rules (" << caseDir << ")\n"
              << "  mesh: the case's own (scripts/makeBlockMeshDict.sh, blockMesh), cell size "
              << box.cellSizeMM() << " mm: " << mesh.nCells() << " cells, "
              << mesh.nInternalFaces() << " internal faces, "
              << mesh.nFaces() - mesh.nInternalFaces() << " boundary faces\n"
              << "  fields: a new instant of U and p before every update (untimed); "
              << updates << " updates per run, " << reps << " runs per rule, interleaved\n"
              << "  build: " << compiledInstructionSet() << "; CPU " << cpuModel() << ", "
              << logicalCpus() << " logical CPUs; OpenFOAM v" << OPENFOAM
              << " (Debian's libraries); " << Foam::viscosityModels::muI::typeName
              << " from libwetgranViscosityModels.so\n"
              << "  malloc: "
              << (defaultMalloc ? "glibc's defaults (--default-malloc)"
                                : "mmap threshold 64 MiB, trim threshold 256 MiB (fields reuse the heap)")
              << "\n  load average at start: " << fixed(loadStart, 2)
              << ". The machine may be shared: cpu share well below 1 means other jobs took"
                 " the core.\n\n";

    const std::vector<EntryTiming> t = timeInterleaved(entries, flow, updates, reps);
    std::cout << "time per viscosity update (median of the runs); ratio: to "
              << baselineRule << " (" << entries[baseline].model << ") in the same run\n";
    printTable(entries, t, baseline, mesh.nCells());
    std::cout << "\nresult fingerprints (hash of every update's nu, internal and boundary "
                 "values; equal bits give equal hashes)\n";
    for (std::size_t e = 0; e < entries.size(); ++e)
      std::cout << "  " << std::left << std::setw(34) << entries[e].label << std::hex
                << std::setw(16) << std::setfill('0') << std::right << t[e].hash
                << std::setfill(' ') << std::dec
                << (t[e].sameEveryRun ? "" : "  (differed between runs: the model keeps state)")
                << "\n";
    std::cout << "\n  load average at end: " << fixed(loadAverage1min(), 2) << "\n";
    if (keep) std::cout << "  case folder kept: " << box.workDir() << "\n";
  } catch (const Foam::error& e) {
    std::cerr << "wetgran-foam-bench: OpenFOAM stopped: " << e.message() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "wetgran-foam-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
