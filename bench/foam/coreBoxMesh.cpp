#include "bench/foam/coreBoxMesh.hpp"

#include "IOdictionary.H"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace wetgran::bench {
namespace {

std::string readTail(const std::string& path, std::size_t lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) all.push_back(line);
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i)
    out += "    " + all[i] + "\n";
  return out;
}

// The folder is removed when the constructor fails: the error carries the log's end.
void run(const std::string& what, const std::string& command, const std::string& log) {
  if (std::system((command + " > '" + log + "' 2>&1").c_str()) != 0)
    throw std::runtime_error(what + " failed; end of its log:\n" + readTail(log, 8));
}

std::string shortNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void copyFrom(const fs::path& from, const fs::path& to) {
  if (!fs::exists(from))
    throw std::runtime_error("the core-box case has no " + from.string() +
                             " (give the case folder with --case)");
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

}  // namespace

CoreBoxMesh::CoreBoxMesh(const std::string& caseDir, double cellSizeMM, bool keep)
    : caseDir_(caseDir), keep_(keep) {
  // Debian's OpenFOAM finds its etc/controlDict through WM_PROJECT_DIR.
  setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 0);
  setenv("FOAM_ETC", "/usr/share/openfoam/etc", 0);

  char tmpl[] = "/tmp/wetgranFoamBench.XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("cannot make a temporary case folder in /tmp");
  workDir_ = tmpl;
  try {
    makeCase(cellSizeMM);
    // Flow rules that #include "$FOAM_CASE/constant/..." (fitted-muI) read this case's.
    setenv("FOAM_CASE", workDir_.c_str(), 1);
    const Foam::fileName root(Foam::fileName(workDir_).path());
    const Foam::fileName name(Foam::fileName(workDir_).name());
    time_ = std::make_unique<Foam::Time>(Foam::Time::controlDictName, root, name);
    mesh_ = std::make_unique<Foam::fvMesh>(Foam::IOobject(
        Foam::fvMesh::defaultRegion, time_->timeName(), *time_, Foam::IOobject::MUST_READ));
  } catch (...) {
    mesh_.reset();
    time_.reset();
    std::error_code ignored;
    fs::remove_all(workDir_, ignored);
    throw;
  }
}

void CoreBoxMesh::makeCase(double cellSizeMM) {
  const fs::path work(workDir_), from(caseDir_);
  fs::create_directories(work / "system");
  fs::create_directories(work / "constant");
  copyFrom(from / "caseParameters", work / "caseParameters");
  // The whole folder: the mesh script calls others of it (writeVentMonitors.sh).
  copyFrom(from / "scripts", work / "scripts");
  copyFrom(from / "system/fvSchemes", work / "system/fvSchemes");
  copyFrom(from / "system/fvSolution", work / "system/fvSolution");
  copyFrom(from / "constant/transportProperties", work / "constant/transportProperties");
  copyFrom(from / "constant/flowRules", work / "constant/flowRules");
  {
    // The rules take their granular pressure from Allrun's system/granularPressure: here
    // interFoam's p ("solver"), the field the benchmark sets before every update.
    std::ofstream gp(work / "system/granularPressure");
    gp << "pRef            pRef [1 -1 -2 0 0 0 0] 0;\npMin            pMin [1 -1 -2 0 0 0 0] 0;\n";
  }
  // The chain's carried rule is #included from the checkout (cases/coreBoxFilling/constant/flowRules).
  setenv("WETGRAN_SOURCE_DIR", fs::absolute(from / "../..").lexically_normal().c_str(), 0);
  {
    // The case's controlDict needs Allrun's caseSettings; the mesh needs none of it.
    std::ofstream cd(work / "system/controlDict");
    cd << "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
          "application interFoam; startFrom startTime; startTime 0; stopAt endTime;\n"
          "endTime 1; deltaT 1; writeControl timeStep; writeInterval 1;\n";
  }

  // The case's own mesh script, with its parameters and, where asked, another cell size
  // (it exits with its reason where the geometry does not fit that grid).
  const std::string size = shortNumber(cellSizeMM);
  const std::string cellOpt = cellSizeMM > 0 ? " cellSize=" + size : "";
  run("scripts/makeBlockMeshDict.sh (cell size " +
          (cellSizeMM > 0 ? size + " mm" : "of caseParameters") + ")",
      "cd '" + workDir_ + "' && bash -c 'set -a; . ./caseParameters;" + cellOpt +
          " bash scripts/makeBlockMeshDict.sh'",
      workDir_ + "/log.makeBlockMeshDict");
  run("blockMesh", "blockMesh -case '" + workDir_ + "'", workDir_ + "/log.blockMesh");
  {
    // The snapped cell size the script used, for the report.
    std::ifstream summary(work / "system/geometrySummary");
    for (std::string line; std::getline(summary, line);)
      if (line.rfind("cellSizeMM=", 0) == 0) cellSizeMM_ = std::stod(line.substr(11));
  }
}

CoreBoxMesh::~CoreBoxMesh() {
  mesh_.reset();
  time_.reset();
  std::error_code ignored;
  if (!keep_ && !workDir_.empty()) fs::remove_all(workDir_, ignored);
}

Foam::dictionary CoreBoxMesh::phaseDictForRule(const std::string& rule) const {
  const fs::path ruleFile = fs::path(workDir_) / "constant/flowRules" / rule;
  if (rule.empty() || rule.find('/') != std::string::npos || !fs::is_regular_file(ruleFile)) {
    std::string known;
    for (const auto& f : fs::directory_iterator(fs::path(workDir_) / "constant/flowRules"))
      known += " " + f.path().filename().string();
    throw std::runtime_error("no flow rule '" + rule + "' in " + caseDir_ +
                             "/constant/flowRules; there are:" + known);
  }
  auto unregistered = [&](const std::string& file) {
    return Foam::IOobject(file, time_->constant(), *mesh_, Foam::IOobject::MUST_READ,
                          Foam::IOobject::NO_WRITE, false);
  };
  const Foam::IOdictionary transport(unregistered("transportProperties"));
  const Foam::wordList phases(transport.get<Foam::wordList>("phases"));
  if (phases.empty())
    throw std::runtime_error(caseDir_ + "/constant/transportProperties lists no phases");
  const Foam::dictionary& phase = transport.subDict(phases[0]);

  // The rule's file is written to be #included in the phase dictionary; read it so, in
  // a file of its own beside transportProperties, so that its own #includes resolve.
  const std::string wrapper = "benchRule." + rule;
  {
    std::ofstream out(fs::path(workDir_) / "constant" / wrapper);
    out << "FoamFile { version 2.0; format ascii; class dictionary; object " << wrapper
        << "; }\n#include \"flowRules/" << rule << "\"\n";
  }
  Foam::dictionary result(Foam::IOdictionary(unregistered(wrapper)));
  result.remove("FoamFile");
  if (!result.found("transportModel"))
    throw std::runtime_error("flow rule " + rule + " sets no transportModel");
  // What the phase gives beside its rule (rho, which the granular models fall back to).
  for (const Foam::entry& e : phase)
    if (!result.found(e.keyword()) && !e.isDict() && e.keyword() != "transportModel")
      result.add(e);
  return result;
}

}  // namespace wetgran::bench
