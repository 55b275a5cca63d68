#include "rheology/app/fitCommands.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "common/atomicWrite.hpp"
#include "common/version.hpp"
#include "rheology/cellTable.hpp"
#include "rheology/flowRuleJson.hpp"
#include "rheology/frictionLaw.hpp"
#include "rheology/muOfI.hpp"
#include "rheology/openFoamDictionary.hpp"
#include "rheology/piecewisePowerLaw.hpp"
#include "rheology/powerLaw.hpp"
#include "rheology/report.hpp"
#include "rheology/rheometerCsv.hpp"
#include "rheology/svgPlot.hpp"
#include "rheology/syntheticFlowCurve.hpp"

namespace wetgran::rheology::app {
namespace {

// Paper section 2: F35 sand, d_P = 0.18 mm, bulk density ~1400 kg/m^3 (Eq. 3).
constexpr double kRheometerGrainDiameter = 1.8e-4;
constexpr double kRheometerBulkDensity = 1400.0;

struct Inputs {
  bool rheometer = false;
  RheometerData rheo;
  std::vector<PressureLevel> levels;
  CellTable cells;
  FlowPoints points;
  std::string selection;
  std::optional<double> diameter, density;  // for I and muICoeffs
  std::vector<std::string> files;
};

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
  SelectionReport report;
  in.points = selectCells(in.cells, o.cells, report);
  in.selection = report.describe();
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

// The ranges foam_solver's models accept (docs/file-formats.md): a fit outside them is
// reported (stderr and report), and the flowRule is still written, so that the user
// sees the numbers; the case would stop at start-up naming the key.
std::vector<std::string> rangeWarnings(const FitResult& f) {
  std::vector<std::string> w;
  const auto has = [&](const char* name) {
    for (const auto& p : f.parameters) if (p.name == name) return true;
    return false;
  };
  const auto note = f.note.empty() ? std::string() : " (" + f.note + ")";
  if (has("c") && f.value("c") < 0.0) {
    w.push_back(f.law + note + ": fitted cohesion c = " + std::to_string(f.value("c")) +
                " Pa < 0 is unphysical and the muI model refuses it; refit with --fix-cohesion 0");
  }
  if (has("muS") && (f.value("muS") < 0.0 || f.value("mu2") < f.value("muS"))) {
    w.push_back(f.law + note + ": muS >= 0 and mu2 >= muS do not hold; the data may not span enough I");
  }
  if (has("muM") && f.value("muM") < 0.0) w.push_back(f.law + note + ": fitted muM < 0");
  if ((f.law == "powerLaw" || f.law == "powerLawI") && f.value("alpha") < 0.0) {
    w.push_back(f.law + note + ": alpha < 0 (shear thickening), outside the paper's laws");
  }
  return w;
}

void finish(const CommonOptions& o, const Inputs& in, Report report, const nlohmann::json& json,
            const std::string& jsonName) {
  common::writeTextAtomically(o.output / jsonName, json.dump(2) + "\n", common::MissingFolder::create);
  report.commandLine = o.commandLine;
  report.inputs = in.files;
  report.selection = in.selection;
  report.outputs.push_back(jsonName);
  for (const auto& f : report.fits) {
    for (const auto& w : rangeWarnings(f)) report.warnings.push_back(w);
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

// strainRateFactor of the written flow rule: 0.5 for DEM cells, none for rheometer data.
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

// The points of pressure level g (rheometer data) or all points (cells: one group).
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

}  // namespace

void runMuI(const CommonOptions& o, const MuIOptions& m) {
  const Inputs in = load(o);
  requireCells(in, "muI");
  MuIFitOptions opt;
  opt.fixedCohesion = m.fixedCohesion;
  if (m.residual != "mu" && m.residual != "tau") {
    throw std::invalid_argument("--residual must be 'mu' or 'tau', not '" + m.residual + "'");
  }
  opt.residual = m.residual == "mu" ? MuIResidual::kFrictionCoefficient : MuIResidual::kShearStress;
  const FitResult fit = fitMuI(in.points.I, in.points.p, in.points.tau, opt);
  const MuICoeffs coeffs = muICoeffs(o, in, fit.value("muS"), fit.value("mu2"), fit.value("I0"), fit.value("c"), &fit);
  common::writeTextAtomically(o.output / "flowRule", flowRuleDictionary(coeffs, std::nullopt, provenance(o, in)), common::MissingFolder::create);
  nlohmann::json j = document(o, in);
  j["fits"].push_back(fitToJson(fit));
  j["flowRule"]["muICoeffs"] = {{"muS", coeffs.muS}, {"mu2", coeffs.mu2}, {"I0", coeffs.I0},
                                {"c", coeffs.c}, {"dP", coeffs.dP}, {"rhoP", coeffs.rhoP}};
    if (coeffs.strainRateFactor) j["flowRule"]["muICoeffs"]["strainRateFactor"] = *coeffs.strainRateFactor;
  Report r;
  r.title = "mu(I) flow rule with cohesion";
  r.fits = {fit};
  r.plots = {{"mu_I.svg", plotFrictionOverInertialNumber(in.points, fit)},
             {"tau_p.svg", plotShearStressOverPressure(in.points, {})},
             {"eta_I.svg", plotViscosityOverInertialNumber(in.points, {}, &fit, "local viscosity (cf. paper Figs. 11-12)")}};
  r.outputs = {"flowRule"};
  finish(o, in, r, j, "flowRule.json");
}

void runFriction(const CommonOptions& o, const FrictionOptions& f) {
  const Inputs in = load(o);
  requireCells(in, "friction");
  const FitResult fit = fitFrictionLaw(in.points.p, in.points.tau, FrictionFitOptions{f.fixedCohesion});
  nlohmann::json j = document(o, in);
  j["fits"].push_back(fitToJson(fit));
  Report r;
  r.title = "macroscopic friction and cohesion";
  r.fits = {fit};
  r.plots = {{"tau_p.svg", plotShearStressOverPressure(in.points, {fit})}};
  // |tau| = mu_m p + c is mu(I) with muS = mu2 = mu_m (I0 then plays no part), so the
  // muI model runs it unchanged; written only where d_P and rho_P are known.
  if (in.diameter && in.density) {
    const MuICoeffs coeffs = muICoeffs(o, in, fit.value("muM"), fit.value("muM"), 1.0, fit.value("c"), nullptr);
    std::string text = provenance(o, in) +
                       "\nconstant friction |tau| = muM p + c written as mu(I) with muS = mu2 = muM "
                       "(I0 has no effect); muM = " + std::to_string(fit.value("muM")) + " +- " +
                       std::to_string(fit.parameter("muM").standardError);
    common::writeTextAtomically(o.output / "flowRule", flowRuleDictionary(coeffs, std::nullopt, text), common::MissingFolder::create);
    j["flowRule"]["muICoeffs"] = {{"muS", coeffs.muS}, {"mu2", coeffs.mu2}, {"I0", coeffs.I0},
                                  {"c", coeffs.c}, {"dP", coeffs.dP}, {"rhoP", coeffs.rhoP}};
    if (coeffs.strainRateFactor) j["flowRule"]["muICoeffs"]["strainRateFactor"] = *coeffs.strainRateFactor;
    r.outputs.push_back("flowRule");
  } else {
    r.warnings.push_back("flowRule not written: the grain diameter and density for I are unknown "
                         "(no /metadata in the inputs); give --particle-diameter and --density");
  }
  finish(o, in, r, j, "flowRule.json");
}

void runPowerLaw(const CommonOptions& o, const PowerLawOptions& pl) {
  const Inputs in = load(o);
  nlohmann::json j = document(o, in);
  Report r;
  std::vector<FitResult> byRate, byI;
  // One fit per pressure level for rheometer data (paper Table 1), one for all cells.
  const std::size_t groups = in.rheometer ? in.levels.size() : 1;
  const std::string variable = pl.flowRuleVariable.empty() ? (in.rheometer ? "gammadot" : "I") : pl.flowRuleVariable;
  if (variable != "gammadot" && variable != "I") {
    throw std::invalid_argument("--flow-rule-variable must be 'gammadot' or 'I', not '" + variable + "'");
  }
  const bool inIForm = variable == "I";
  for (std::size_t g = 0; g < groups; ++g) {
    const FlowPoints pts = groupPoints(in, g);
    FitResult rate = fitPowerLaw(pts.gammadot, pts.eta, {"gammadot", pl.reference});
    if (in.rheometer) rate.note = in.points.seriesNames[g];
    // Without external load (p_e = 0) there is no I_g (Eq. 3): the gammadot law only.
    const bool haveI = !in.rheometer || in.levels[g].pe > 0.0;
    if (inIForm && !haveI) {
      throw std::invalid_argument("the level p_e = 0 has no I_g (Eq. 3); use --flow-rule-variable gammadot");
    }
    FitResult inI = haveI ? fitPowerLaw(pts.I, pts.eta, {"I", 1.0}) : FitResult{};
    inI.note = rate.note;
    GranularPowerLawCoeffs coeffs;
    coeffs.strainRateFactor = strainRateFactor(o, in);
    if (inIForm) {
      coeffs.inI = true;
      coeffs.K = inI.value("K");
      coeffs.alpha = inI.value("alpha");
      coeffs.IRef = inI.value("IRef");
      coeffs.dP = need(in.diameter, "particle diameter", "--particle-diameter");
      coeffs.rhoP = need(in.density, "particle density", "--density");
      coeffs.fit = &inI;
    } else {
      coeffs.K = rate.value("K");
      coeffs.alpha = rate.value("alpha");
      coeffs.gammaDotRef = pl.reference;
      coeffs.fit = &rate;
    }
    const std::string name = groups == 1 ? "flowRule" : "flowRule_pe" + levelName(in.levels[g].pe);
    common::writeTextAtomically(o.output / name, flowRuleDictionary(std::nullopt, coeffs, provenance(o, in) +
                                                                (rate.note.empty() ? "" : "\n" + rate.note)), common::MissingFolder::create);
    nlohmann::json rateJson = fitToJson(rate), iJson = haveI ? fitToJson(inI) : nlohmann::json();
    (inIForm ? iJson : rateJson)["flowRuleFile"] = name;
    if (in.rheometer) rateJson["pe"] = iJson["pe"] = in.levels[g].pe;
    j["fits"].push_back(rateJson);
    if (haveI) j["fits"].push_back(iJson);
    r.outputs.push_back(name);
    byRate.push_back(rate);
    if (haveI) byI.push_back(inI);
  }
  r.title = in.rheometer ? "power-law flow rules per pressure level (paper Eq. 2, Table 1)"
                         : "local power-law flow rules";
  r.fits = byRate;
  r.fits.insert(r.fits.end(), byI.begin(), byI.end());
  r.plots = {{"eta_gammadot.svg", plotViscosityOverStrainRate(in.points, byRate, in.rheometer
                                      ? "apparent viscosity over shear rate (cf. paper Fig. 2)"
                                      : "local viscosity over strain rate")},
             {"eta_I.svg", plotViscosityOverInertialNumber(in.points, byI, nullptr, in.rheometer
                               ? "apparent viscosity over I_g (cf. paper Fig. 3)"
                               : "local viscosity over I (cf. paper Figs. 11-12)")}};
  finish(o, in, r, j, "flowRule.json");
}

void runPiecewise(const CommonOptions& o, const PiecewiseOptions& pw) {
  const Inputs in = load(o);
  const std::string variable = pw.variable.empty() ? (in.rheometer ? "gammadot" : "I") : pw.variable;
  nlohmann::json j = document(o, in);
  Report r;
  const std::size_t groups = in.rheometer ? in.levels.size() : 1;
  for (std::size_t g = 0; g < groups; ++g) {
    const FlowPoints pts = groupPoints(in, g);
    FitResult fit = fitPiecewisePowerLaw(variable == "I" ? pts.I : pts.gammadot, pts.eta,
                                         {pw.breaks, pw.minPointsPerSegment, variable, 1.0});
    if (in.rheometer) fit.note = in.points.seriesNames[g];
    j["fits"].push_back(fitToJson(fit));
    r.fits.push_back(fit);
  }
  r.title = "piecewise power law (paper section 2: regimes of dry sand)";
  if (variable == "I") {
    r.plots = {{"eta_I.svg", plotViscosityOverInertialNumber(in.points, r.fits, nullptr, "viscosity over I, piecewise power law")}};
  } else {
    r.plots = {{"eta_gammadot.svg", plotViscosityOverStrainRate(in.points, r.fits, "viscosity over shear rate, piecewise power law")}};
  }
  // No foam_solver model reads a piecewise law: JSON and report only.
  finish(o, in, r, j, "flowRule.json");
}

void runTable(const CommonOptions& o, const MuTableOptions& t) {
  const Inputs in = load(o);
  requireCells(in, "table");
  const MuTable table = binMuTable(in.points, t);
  common::writeTextAtomically(o.output / "muTable",
                      muTableDictionary(table, provenance(o, in) +
                                                   "\nI and mu from DEM cells: set strainRateFactor " +
                                                   shortNumber(o.cellsStrainRateFactor) +
                                                   " in granularTableCoeffs (paper Eq. 16 has the 1/2)"), common::MissingFolder::create);
  nlohmann::json j = document(o, in);
  j["muTable"] = muTableToJson(table);
  Report r;
  r.title = "tabulated flow rule mu(I, p)";
  r.outputs = {"muTable"};
  SvgPlot plot("mu = |tau|/p of the cells and the table rows", "I [-]", "|tau|/p [-]", true, false);
  std::vector<double> mu(in.points.size());
  for (std::size_t i = 0; i < mu.size(); ++i) mu[i] = in.points.tau[i] / in.points.p[i];
  plot.addPoints(in.points.I, mu, "cells", 0, in.points.gammadot);
  for (std::size_t a = 0; a < table.p.size(); ++a) {
    std::vector<double> row(table.I.size());
    for (std::size_t b = 0; b < row.size(); ++b) row[b] = table.mu(a, b);
    plot.addCurve(table.I, row, "p = " + std::to_string(std::lround(table.p[a])) + " Pa", int(a + 1), a % 2 == 1);
  }
  r.plots = {{"muTable.svg", plot.render()}, {"tau_p.svg", plotShearStressOverPressure(in.points, {})}};
  finish(o, in, r, j, "muTable.json");
}

void runSynthesize(const SynthesizeOptions& s) {
  std::vector<PowerLawCurve> curves;
  for (const auto& text : s.curves) {
    PowerLawCurve c;
    char extra = 0;
    if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &c.K, &c.alpha, &c.pe, &extra) != 3) {
      throw std::invalid_argument("--curve '" + text + "': expected K,alpha,p_e (e.g. 2084,0.90,4000)");
    }
    curves.push_back(c);
  }
  if (curves.empty()) throw std::invalid_argument("give at least one --curve K,alpha,p_e");
  const RheometerData data =
      makePowerLawCurves(curves, {s.gammadotMin, s.gammadotMax, s.points, s.noise, s.seed});
  std::ostringstream comment;
  comment << "SYNTHETIC flow curves made by wetgran-fit " << versionString()
          << " from power-law parameters, NOT measurements:\n"
          << "eta_g = K gammadot_g^-alpha (paper Eq. 2) x (1 + " << s.noise << " N(0,1)), seed " << s.seed
          << ", " << s.points << " log-spaced rates in [" << s.gammadotMin << ", " << s.gammadotMax << "] 1/s\n";
  for (const auto& c : curves) comment << "curve: K = " << c.K << ", alpha = " << c.alpha << ", p_e = " << c.pe << " Pa\n";
  if (!s.comment.empty()) comment << s.comment << "\n";
  common::writeTextAtomically(s.output, rheometerCsvText(data, comment.str()), common::MissingFolder::create);
  std::cout << "wrote " << s.output.string() << " (" << data.size() << " rows)\n";
}

}  // namespace wetgran::rheology::app
