// The subcommands of wetgran-fit that fit and write a flow rule, one function each;
// what they share (inputs, provenance, report, warnings) is in fitInputs.
#include "rheology/app/fitCommands.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "common/atomicWrite.hpp"
#include "common/version.hpp"
#include "rheology/app/fitInputs.hpp"
#include "rheology/fits/frictionLaw.hpp"
#include "rheology/fits/muOfI.hpp"
#include "rheology/fits/muTable.hpp"
#include "rheology/fits/piecewisePowerLaw.hpp"
#include "rheology/fits/powerLaw.hpp"
#include "rheology/plots/fitPlots.hpp"
#include "rheology/plots/svgPlot.hpp"
#include "rheology/readers/rheometerCsv.hpp"
#include "rheology/readers/syntheticFlowCurve.hpp"
#include "rheology/writers/flowRuleJson.hpp"
#include "rheology/writers/openFoamDictionary.hpp"
#include "rheology/writers/report.hpp"

namespace wetgran::rheology::app {

namespace {

// --clamp-cohesion: a fitted c < 0 (a short run's noise, a dry material) is written as
// c = 0, with a warning; the other coefficients stay those of the fit with c free.
void clampCohesion(MuICoeffs& coeffs, bool allowed, std::vector<std::string>& warnings) {
  if (!allowed || !(coeffs.c < 0.0)) return;
  warnings.push_back("fitted c = " + shortNumber(coeffs.c) + " Pa < 0 written as c = 0 (--clamp-cohesion); "
                     "--fix-cohesion 0 refits the other coefficients with c = 0");
  coeffs.c = 0.0;
}

// Writes no rule the OpenFOAM model refuses at start-up (foam_solver/viscosityModels):
// throws naming `file`, each refused coefficient and the fit (printed, so not lost).
template <class Coeffs>
void requireModelAccepts(const Coeffs& coeffs, const std::string& file, const FitResult* fit) {
  const std::vector<std::string> refusals = modelRefusals(coeffs);
  if (refusals.empty()) return;
  std::string message = file + " not written: the OpenFOAM model would refuse it:";
  for (const std::string& r : refusals) message += "\n  " + r;
  if (fit) message += "\nthe fit was:\n" + fitMarkdown(*fit);
  message += "\nfit more cells (a longer run, more runs, a wider I range) or fix a coefficient "
             "(--fix-cohesion 0; --clamp-cohesion writes a negative c as 0)";
  throw std::runtime_error(message);
}

// The warnings of the fit a dictionary is written from (an ill-posed law: alpha > 1),
// as lines of its header, so that whoever runs the case reads them there too.
std::string warningLines(const FitResult& fit) {
  std::string lines;
  for (const std::string& w : flowRuleWarnings(fit)) lines += "\nWARNING: " + w;
  return lines;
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
  MuICoeffs coeffs = muICoeffs(o, in, fit.value("muS"), fit.value("mu2"), fit.value("I0"), fit.value("c"), &fit);
  std::vector<std::string> warnings;
  clampCohesion(coeffs, m.clampCohesion, warnings);
  requireModelAccepts(coeffs, (o.output / "flowRule").string(), &fit);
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
  r.warnings = warnings;
  finish(o, in, r, j, "flowRule.json");
}

void runFriction(const CommonOptions& o, const FrictionOptions& f) {
  const Inputs in = load(o);
  requireCells(in, "friction");
  const FitResult fit = fitFrictionLaw(in.points.p, in.points.tau,
                                       FrictionFitOptions{f.fixedCohesion, in.points.tauError, in.points.pError,
                                                          in.points.effectiveSamples});
  nlohmann::json j = document(o, in);
  j["fits"].push_back(fitToJson(fit));
  Report r;
  r.title = "macroscopic friction and cohesion";
  r.fits = {fit};
  r.plots = {{"tau_p.svg", plotShearStressOverPressure(in.points, {fit})}};
  // |tau| = mu_m p + c is mu(I) with muS = mu2 = mu_m (I0 then plays no part), so the
  // muI model runs it unchanged; written only where d_P and rho_P are known.
  if (in.diameter && in.density) {
    MuICoeffs coeffs = muICoeffs(o, in, fit.value("muM"), fit.value("muM"), 1.0, fit.value("c"), nullptr);
    clampCohesion(coeffs, f.clampCohesion, r.warnings);
    requireModelAccepts(coeffs, (o.output / "flowRule").string(), &fit);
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
    requireModelAccepts(coeffs, (o.output / name).string(), coeffs.fit);
    common::writeTextAtomically(o.output / name, flowRuleDictionary(std::nullopt, coeffs, provenance(o, in) +
                                                                (rate.note.empty() ? "" : "\n" + rate.note) +
                                                                warningLines(*coeffs.fit)), common::MissingFolder::create);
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
  // The table carries the strain rate its I was computed with (DEM cells: 0.5, paper
  // Eq. 16 has the 1/2); granularTable takes it from the table, so that a case's default
  // cannot put I off by a factor 2 (docs/foam-solver.md).
  const std::optional<double> factor = strainRateFactor(o, in);
  common::writeTextAtomically(o.output / "muTable", muTableDictionary(table, factor, provenance(o, in)),
                              common::MissingFolder::create);
  nlohmann::json j = document(o, in);
  j["muTable"] = muTableToJson(table);
  if (factor) j["muTable"]["strainRateFactor"] = *factor;
  Report r;
  r.warnings = muTableWarnings(table);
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
