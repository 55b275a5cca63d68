#include "rheology/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/atomicWrite.hpp"
#include "common/version.hpp"
#include "rheology/flowRuleJson.hpp"
#include "rheology/frictionLaw.hpp"
#include "rheology/muOfI.hpp"
#include "rheology/piecewisePowerLaw.hpp"
#include "rheology/powerLaw.hpp"
#include "rheology/svgPlot.hpp"

namespace wetgran::rheology {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::vector<double> logSpace(double lo, double hi, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(lo * std::pow(hi / lo, double(k) / (n - 1)));
  return v;
}

const DataRange* findRange(const FitResult& f, const std::string& variable) {
  for (const auto& r : f.ranges) {
    if (r.variable == variable) return &r;
  }
  return nullptr;
}

// Adds one marker series per point series (run or pressure level).
void addSeries(SvgPlot& plot, const FlowPoints& pts, const std::vector<double>& x, const std::vector<double>& y,
               bool sizeByStrainRate) {
  for (std::size_t s = 0; s < std::max<std::size_t>(pts.seriesNames.size(), 1); ++s) {
    std::vector<double> xs, ys, sizes;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (pts.series[i] != s) continue;
      xs.push_back(x[i]);
      ys.push_back(y[i]);
      sizes.push_back(pts.gammadot[i]);
    }
    if (xs.empty()) continue;
    plot.addPoints(xs, ys, s < pts.seriesNames.size() ? pts.seriesNames[s] : "data", int(s),
                   sizeByStrainRate ? sizes : std::vector<double>{});
  }
}

std::string curveLabel(const FitResult& f) {
  std::string label = f.note.empty() ? "fit" : f.note;
  if (f.law == "powerLaw" || f.law == "powerLawI") {
    label += ": K=" + num(f.value("K")) + ", α=" + num(f.value("alpha"));
  } else if (f.law == "friction") {
    label += ": μ_m=" + num(f.value("muM")) + ", c=" + num(f.value("c")) + " Pa";
  }
  return label;
}

}  // namespace

std::string plotShearStressOverPressure(const FlowPoints& pts, const std::vector<FitResult>& fits) {
  SvgPlot plot("shear stress over pressure (cf. paper Fig. 10; symbol size ~ strain rate)", "p [Pa]",
               "|tau| [Pa]", false, false);
  addSeries(plot, pts, pts.p, pts.tau, true);
  int style = 0;
  for (const auto& f : fits) {
    if (f.law != "friction") continue;
    const DataRange* r = findRange(f, "p");
    const std::vector<double> x{0.0, r ? r->max : *std::max_element(pts.p.begin(), pts.p.end())};
    plot.addCurve(x, {frictionLaw(x[0], f.value("muM"), f.value("c")), frictionLaw(x[1], f.value("muM"), f.value("c"))},
                  curveLabel(f), style, style > 0);
    ++style;
  }
  return plot.render();
}

std::string plotFrictionOverInertialNumber(const FlowPoints& pts, const FitResult& f) {
  // (|tau| - c)/p against I collapses the cells onto mu(I) whatever their pressure.
  const double c = f.value("c");
  std::vector<double> mu(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) mu[i] = (pts.tau[i] - c) / pts.p[i];
  SvgPlot plot("friction coefficient over inertial number", "I [-]", "(|tau| - c)/p [-]", true, false);
  addSeries(plot, pts, pts.I, mu, true);
  const DataRange* r = findRange(f, "I");
  const std::vector<double> x = logSpace(r->min, r->max, 100);
  std::vector<double> y;
  for (double I : x) y.push_back(muOfI(I, f.value("muS"), f.value("mu2"), f.value("I0")));
  plot.addCurve(x, y, "mu(I): muS=" + num(f.value("muS")) + ", mu2=" + num(f.value("mu2")) + ", I0=" + num(f.value("I0")), 1);
  return plot.render();
}

std::string plotViscosityOverInertialNumber(const FlowPoints& pts, const std::vector<FitResult>& fits,
                                            const FitResult* muI, const std::string& title) {
  SvgPlot plot(title, "I [-]", "eta [Pa s]", true, true);
  addSeries(plot, pts, pts.I, pts.eta, true);
  int style = 0;
  for (const auto& f : fits) {
    const DataRange* r = findRange(f, "I");
    if (!r || (f.law != "powerLawI" && f.law != "piecewisePowerLaw")) continue;
    const std::vector<double> x = logSpace(r->min, r->max, 200);
    std::vector<double> y;
    for (double I : x) {
      y.push_back(f.law == "powerLawI" ? powerLaw(I, f.value("K"), f.value("alpha"), f.value("IRef"))
                                       : piecewisePowerLaw(f, I));
    }
    plot.addCurve(x, y, curveLabel(f), style, style % 2 == 1);
    ++style;
  }
  if (muI) {
    // mu(I) gives eta = (mu(I) p + c)/gammadot, which depends on p as well: show it at the cells.
    std::vector<double> model(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      model[i] = (muOfI(pts.I[i], muI->value("muS"), muI->value("mu2"), muI->value("I0")) * pts.p[i] +
                  muI->value("c")) / pts.gammadot[i];
    }
    plot.addPoints(pts.I, model, "mu(I) fit at the cells", 4);
  }
  return plot.render();
}

std::string plotViscosityOverStrainRate(const FlowPoints& pts, const std::vector<FitResult>& fits,
                                        const std::string& title) {
  SvgPlot plot(title, "shear rate [1/s]", "eta [Pa s]", true, true);
  addSeries(plot, pts, pts.gammadot, pts.eta, false);
  int style = 0;
  for (const auto& f : fits) {
    const DataRange* r = findRange(f, "gammadot");
    if (!r || (f.law != "powerLaw" && f.law != "piecewisePowerLaw")) continue;
    const std::vector<double> x = logSpace(r->min, r->max, 200);
    std::vector<double> y;
    for (double g : x) {
      y.push_back(f.law == "powerLaw" ? powerLaw(g, f.value("K"), f.value("alpha"), f.value("gammaDotRef"))
                                      : piecewisePowerLaw(f, g));
    }
    plot.addCurve(x, y, curveLabel(f), style, style % 2 == 1);
    ++style;
  }
  return plot.render();
}

std::string fitMarkdown(const FitResult& f) {
  std::ostringstream s;
  s << "### " << f.law << (f.note.empty() ? "" : " (" + f.note + ")") << "\n\n`" << f.formula << "`\n\n"
    << "| parameter | value | standard error | unit |\n|---|---|---|---|\n";
  for (const auto& p : f.parameters) {
    s << "| " << p.name << " | " << num(p.value) << " | " << (p.fixed ? "fixed" : num(p.standardError)) << " | "
      << (p.unit.empty() ? "-" : p.unit) << " |\n";
  }
  s << "\nR² = " << num(f.rSquared) << " (residuals in " << f.residual << ", standard deviation "
    << num(f.residualStandardDeviation) << "), " << f.pointCount << " points; data range:";
  for (const auto& r : f.ranges) {
    s << " " << num(r.min) << " <= " << r.variable << " <= " << num(r.max) << (r.unit.empty() ? "" : " " + r.unit) << ";";
  }
  s << "\n\n";
  return s.str();
}

void writeReport(const std::filesystem::path& folder, const Report& r) {
  std::ostringstream s;
  s << "# " << r.title << "\n\nWritten by wetgran-fit " << versionString() << ".\n\n"
    << "Command: `" << r.commandLine << "`\n\nInputs:\n\n";
  for (const auto& in : r.inputs) s << "- `" << in << "`\n";
  if (!r.warnings.empty()) {
    s << "\n## Warnings\n\n";
    for (const auto& w : r.warnings) s << "- " << w << "\n";
  }
  s << "\n## Point selection\n\n```\n" << r.selection << "\n```\n\n## Fits\n\n";
  for (const auto& f : r.fits) s << fitMarkdown(f);
  if (r.fits.empty()) s << "(no fit: see the table files)\n\n";
  s << "## Plots\n\n";
  for (const auto& [name, svg] : r.plots) {
    s << "![" << name << "](" << name << ")\n\n";
    common::writeTextAtomically(folder / name, svg, common::MissingFolder::create);
  }
  s << "## Files\n\n";
  for (const auto& out : r.outputs) s << "- `" << out << "`\n";
  s << "- `report.md` (this file)\n";
  common::writeTextAtomically(folder / "report.md", s.str(), common::MissingFolder::create);
}

}  // namespace wetgran::rheology
