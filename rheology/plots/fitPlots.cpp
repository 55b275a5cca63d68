#include "rheology/plots/fitPlots.hpp"

#include <algorithm>
#include <cmath>

#include "rheology/fits/flowRules.hpp"
#include "rheology/fits/muOfI.hpp"
#include "rheology/plots/svgPlot.hpp"

namespace wetgran::rheology {
namespace {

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

// The legend entry of a fitted curve: its note (run, pressure level) and what its row adds.
std::string curveLabel(const FitResult& f, const FlowRule& rule) {
  std::string label = f.note.empty() ? "fit" : f.note;
  if (rule.curveLabel) label += rule.curveLabel(f);
  return label;
}

}  // namespace

std::string plotShearStressOverPressure(const FlowPoints& pts, const std::vector<FitResult>& fits) {
  SvgPlot plot("shear stress over pressure (cf. paper Fig. 10; symbol size ~ strain rate)", "p [Pa]",
               "|tau| [Pa]", false, false);
  addSeries(plot, pts, pts.p, pts.tau, true);
  int style = 0;
  for (const auto& f : fits) {
    const FlowRule* rule = findFlowRule(f);
    if (!rule || !rule->shearStress) continue;
    const DataRange* r = findRange(f, "p");
    const std::vector<double> x{0.0, r ? r->max : *std::max_element(pts.p.begin(), pts.p.end())};
    plot.addCurve(x, {rule->shearStress(f, x[0]), rule->shearStress(f, x[1])}, curveLabel(f, *rule), style, style > 0);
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
  plot.addCurve(x, y, "mu(I): muS=" + compactNumber(f.value("muS")) + ", mu2=" + compactNumber(f.value("mu2")) + ", I0=" + compactNumber(f.value("I0")), 1);
  return plot.render();
}

std::string plotViscosityOverInertialNumber(const FlowPoints& pts, const std::vector<FitResult>& fits,
                                            const FitResult* muI, const std::string& title) {
  SvgPlot plot(title, "I [-]", "eta [Pa s]", true, true);
  addSeries(plot, pts, pts.I, pts.eta, true);
  int style = 0;
  for (const auto& f : fits) {
    const FlowRule* rule = findFlowRule(f);
    const DataRange* r = findRange(f, "I");
    if (!r || !rule || !rule->viscosity) continue;
    const std::vector<double> x = logSpace(r->min, r->max, 200);
    std::vector<double> y;
    for (double I : x) y.push_back(rule->viscosity(f, I));
    plot.addCurve(x, y, curveLabel(f, *rule), style, style % 2 == 1);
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
    const FlowRule* rule = findFlowRule(f);
    const DataRange* r = findRange(f, "gammadot");
    if (!r || !rule || !rule->viscosity) continue;
    const std::vector<double> x = logSpace(r->min, r->max, 200);
    std::vector<double> y;
    for (double g : x) y.push_back(rule->viscosity(f, g));
    plot.addCurve(x, y, curveLabel(f, *rule), style, style % 2 == 1);
    ++style;
  }
  return plot.render();
}

}  // namespace wetgran::rheology
