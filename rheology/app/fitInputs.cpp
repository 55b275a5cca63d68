#include "rheology/app/fitInputs.hpp"

#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "common/atomicWrite.hpp"
#include "common/fieldsLayout.hpp"
#include "common/version.hpp"
#include "rheology/fits/flowRules.hpp"
#include "rheology/writers/flowRuleJson.hpp"

namespace wetgran::rheology::app {
namespace {

// Paper section 2: F35 sand, d_P = 0.18 mm, bulk density ~1400 kg/m^3 (Eq. 3).
constexpr double kRheometerGrainDiameter = 1.8e-4;
constexpr double kRheometerBulkDensity = 1400.0;

// The shear-band verdict of each DEM input (issue 10, item 3): the cells of a failed
// experiment (no band, a band off the split or outside the gap) do not hold the split-bottom flow, and a flow
// rule fitted to them would look as good as any; refused unless --accept-failed-band.
// Returns one line per input for the selection text.
std::string judgeShearBands(const CommonOptions& o, const CellTable& cells, std::vector<std::string>& warnings) {
  std::string lines;
  for (const CellTable::Run& run : cells.runs) {
    const std::string file = run.file.string();
    const std::string from = run.verdictFile == run.file ? "" : " (from " + run.verdictFile.string() + ")";
    if (run.verdict.empty()) {
      lines += "\nshear-band verdict of " + file + ": none recorded (a file written before the verdict, or a "
               "cells.csv without its fields file): check its shearBands.csv yourself";
      continue;
    }
    lines += "\nshear-band verdict of " + file + from + ": " + run.verdict + ": " + run.verdictText;
    if (!fieldsLayout::verdict::isFailure(run.verdict)) continue;
    const std::string what = file + from + " is a failed experiment (shear-band verdict " + run.verdict + "): " +
                             run.verdictText;
    if (!o.acceptFailedBand) {
      throw std::runtime_error(what + ".\nIts cells do not hold the split-bottom shear flow, so a flow rule fitted to them "
                               "would be wrong; rerun the experiment, or pass --accept-failed-band to fit them "
                               "anyway (docs/rheology.md)");
    }
    warnings.push_back(what + "; fitted anyway (--accept-failed-band)");
  }
  return lines;
}

}  // namespace

Inputs load(const CommonOptions& o) {
  if (o.inputs.empty()) throw std::invalid_argument("no input file given");
  Inputs in;
  for (const auto& f : o.inputs) {
    in.files.push_back(f.string());
    if (!std::filesystem::exists(f)) throw std::runtime_error("input file '" + f.string() + "' does not exist");
  }
  const bool firstIsRheometer = !isHdf5File(o.inputs[0]) && looksLikeRheometerCsv(o.inputs[0]);
  if (firstIsRheometer) {
    if (o.inputs.size() > 1) {
      throw std::invalid_argument("give one rheometer CSV per call (one material); got " +
                                  std::to_string(o.inputs.size()) + " inputs");
    }
    in.rheometer = true;
    const RheometerData all = readRheometerCsv(o.inputs[0]);
    // Window on the shear rate (paper Table 1: 0.4 < gammadot_g < 200 1/s); rows outside
    // are counted and reported, not dropped silently.
    std::size_t outside = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (all.gammadot[i] < o.gammadotMin || all.gammadot[i] > o.gammadotMax) {
        ++outside;
        continue;
      }
      in.rheo.gammadot.push_back(all.gammadot[i]);
      in.rheo.tau.push_back(all.tau[i]);
      in.rheo.eta.push_back(all.eta[i]);
      in.rheo.pe.push_back(all.pe[i]);
      in.rheo.line.push_back(all.line[i]);
    }
    in.rheo.file = all.file;
    if (in.rheo.size() == 0) {
      throw std::invalid_argument(o.inputs[0].string() + ": no row inside the shear-rate window "
                                  "[--gammadot-min, --gammadot-max]");
    }
    in.levels = groupByPressure(in.rheo, o.pressureTolerance);
    in.diameter = o.particleDiameter.value_or(kRheometerGrainDiameter);
    in.density = o.density.value_or(kRheometerBulkDensity);
    in.points = rheometerPoints(in.rheo, in.levels, *in.diameter, *in.density);
    std::ostringstream s;
    s << in.rheo.size() << " of " << all.size() << " rows used; " << outside
      << " outside the shear-rate window [" << o.gammadotMin << ", " << o.gammadotMax
      << "] 1/s [--gammadot-min, --gammadot-max]\n"
      << in.levels.size() << " pressure level(s) (rows within " << o.pressureTolerance * 100
      << " % of p_e grouped, --pressure-tolerance):";
    for (const auto& l : in.levels) s << " " << l.pe << " Pa (" << l.rows.size() << " rows);";
    s << "\nI_g = gammadot_g d_P / sqrt(p_e/rho) with d_P = " << *in.diameter << " m, rho = " << *in.density
      << " kg/m^3 [--particle-diameter, --density]";
    in.selection = s.str();
    return in;
  }
  for (const auto& f : o.inputs) {
    if (!isHdf5File(f) && looksLikeRheometerCsv(f)) {
      throw std::invalid_argument("'" + f.string() + "' is a rheometer CSV; it cannot be mixed with DEM cell tables");
    }
    CellTable t;
    try {
      t = readCellTable(f);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string(e.what()) +
                               "\n(input is read as a DEM cell table: fields.h5 or cells.csv; a "
                               "rheometer CSV needs the column gammadot_g[1/s], docs/rheology.md)");
    }
    in.cells.append(t);
  }
  const std::string verdicts = judgeShearBands(o, in.cells, in.warnings);
  SelectionReport report;
  in.points = selectCells(in.cells, o.cells, report);
  in.selection = report.describe() + verdicts;
  in.diameter = o.particleDiameter;
  in.density = o.density;
  if (!in.diameter) {
    try { in.diameter = in.cells.particleDiameter(); } catch (const std::exception&) {}
  }
  if (!in.density) {
    try { in.density = in.cells.particleDensity(); } catch (const std::exception&) {}
  }
  return in;
}

std::string provenance(const CommonOptions& o, const Inputs& in) {
  std::ostringstream s;
  s << "written by wetgran-fit " << versionString() << "\ncommand: " << o.commandLine << "\ninputs:";
  for (const auto& f : in.files) s << " " << f;
  return s.str();
}

nlohmann::json document(const CommonOptions& o, const Inputs& in) {
  nlohmann::json j;
  j["wetgran"] = versionString();
  j["command"] = o.commandLine;
  j["inputs"] = in.files;
  j["source"] = in.rheometer ? "rheometer" : "dem-cells";
  j["selection"] = in.selection;
  if (in.diameter) j["particleDiameter"] = *in.diameter;
  if (in.density) j["density"] = *in.density;
  j["fits"] = nlohmann::json::array();
  return j;
}

void finish(const CommonOptions& o, const Inputs& in, Report report, const nlohmann::json& json,
            const std::string& jsonName) {
  common::writeTextAtomically(o.output / jsonName, json.dump(2) + "\n", common::MissingFolder::create);
  report.commandLine = o.commandLine;
  report.inputs = in.files;
  report.selection = in.selection;
  report.outputs.push_back(jsonName);
  // The ranges foam_solver's models accept and the ill-posed laws (docs/rheology.md),
  // checked by each law's flow-rule row: reported on stderr and in the report; the
  // flowRule is still written (with the warning in its header), so that the user sees
  // the numbers.
  report.warnings.insert(report.warnings.begin(), in.warnings.begin(), in.warnings.end());
  // The coarse graining's own warnings about the fields fitted (an unresolved band: gammadot
  // low and eta high inside it; phi above the densest packing) travel with its file.
  for (const auto& run : in.cells.runs) {
    for (const auto& w : run.averagingWarnings) report.warnings.push_back(run.file.string() + ": " + w);
  }
  for (const auto& f : report.fits) {
    for (const auto& w : flowRuleWarnings(f)) report.warnings.push_back(w);
  }
  for (const auto& w : report.warnings) std::cerr << "wetgran-fit: warning: " << w << "\n";
  writeReport(o.output, report);
  std::cout << in.selection << "\n";
  for (const auto& f : report.fits) std::cout << "\n" << fitMarkdown(f);
  std::cout << "wrote " << (o.output / "report.md").string() << " and the files it lists\n";
}

void requireCells(const Inputs& in, const std::string& command) {
  if (in.rheometer) {
    throw std::invalid_argument("'" + command + "' fits local DEM cells (fields.h5 or cells.csv); '" +
                                in.files[0] + "' is a rheometer CSV: use 'powerlaw' or 'piecewise'");
  }
}

double need(const std::optional<double>& v, const char* what, const char* option) {
  if (!v) {
    throw std::invalid_argument(std::string("the ") + what + " is neither in /metadata of the inputs nor given by " + option);
  }
  return *v;
}

std::string shortNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::optional<double> strainRateFactor(const CommonOptions& o, const Inputs& in) {
  if (in.rheometer) return std::nullopt;
  return o.cellsStrainRateFactor;
}

MuICoeffs muICoeffs(const CommonOptions& o, const Inputs& in, double muS, double mu2, double I0, double c,
                    const FitResult* fit) {
  MuICoeffs m;
  m.muS = muS;
  m.mu2 = mu2;
  m.I0 = I0;
  m.c = c;
  m.dP = need(in.diameter, "particle diameter", "--particle-diameter");
  m.rhoP = need(in.density, "particle density", "--density");
  m.fit = fit;
  m.strainRateFactor = strainRateFactor(o, in);
  return m;
}

FlowPoints groupPoints(const Inputs& in, std::size_t g) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    if (!in.rheometer || in.points.series[i] == g) rows.push_back(i);
  }
  return in.points.subset(rows);
}

std::string levelName(double pe) {
  std::ostringstream s;
  s << std::llround(pe) << "Pa";
  return s.str();
}

}  // namespace wetgran::rheology::app
