#include "rheology/writers/flowRuleJson.hpp"

#include <cmath>

namespace wetgran::rheology {

nlohmann::json fitToJson(const FitResult& fit, bool withResiduals) {
  nlohmann::json j;
  j["law"] = fit.law;
  j["formula"] = fit.formula;
  if (!fit.note.empty()) j["note"] = fit.note;
  j["residual"] = fit.residual;
  nlohmann::json params = nlohmann::json::object();
  std::vector<std::string> names;
  for (const auto& p : fit.parameters) {
    params[p.name] = {{"value", p.value}, {"standardError", p.standardError}, {"unit", p.unit},
                      {"fixed", p.fixed}};
    names.push_back(p.name);
  }
  j["parameters"] = params;
  j["covarianceOrder"] = names;
  nlohmann::json cov = nlohmann::json::array();
  for (Eigen::Index a = 0; a < fit.covariance.rows(); ++a) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index b = 0; b < fit.covariance.cols(); ++b) row.push_back(fit.covariance(a, b));
    cov.push_back(row);
  }
  j["covariance"] = cov;
  j["rSquared"] = fit.rSquared;
  j["residualStandardDeviation"] = fit.residualStandardDeviation;
  j["points"] = fit.pointCount;
  if (!fit.weighting.note.empty()) {
    const FitWeighting& w = fit.weighting;
    j["weighting"] = {{"weighted", w.weighted}, {"note", w.note}, {"effectiveSampleCells", w.effectiveSampleCells}};
    // JSON has no NaN: an absent value is left out.
    if (std::isfinite(w.reducedChiSquare)) j["weighting"]["reducedChiSquare"] = w.reducedChiSquare;
    if (std::isfinite(w.medianEffectiveSamples)) j["weighting"]["medianEffectiveSamples"] = w.medianEffectiveSamples;
    if (std::isfinite(w.totalEffectiveSamples)) j["weighting"]["totalEffectiveSamples"] = w.totalEffectiveSamples;
  }
  nlohmann::json ranges = nlohmann::json::object();
  for (const auto& r : fit.ranges) ranges[r.variable] = {{"min", r.min}, {"max", r.max}, {"unit", r.unit}};
  j["dataRange"] = ranges;
  if (withResiduals) j["residuals"] = fit.residuals;
  return j;
}

nlohmann::json muTableToJson(const MuTable& t) {
  nlohmann::json j;
  j["I"] = t.I;
  j["p"] = t.p;
  j["IEdges"] = t.iEdges;
  j["pEdges"] = t.pEdges;
  nlohmann::json mu = nlohmann::json::array(), count = nlohmann::json::array(),
                 filled = nlohmann::json::array();
  for (Eigen::Index a = 0; a < t.mu.rows(); ++a) {
    nlohmann::json m = nlohmann::json::array(), c = nlohmann::json::array(), f = nlohmann::json::array();
    for (Eigen::Index b = 0; b < t.mu.cols(); ++b) {
      m.push_back(t.mu(a, b));
      c.push_back(t.count(a, b));
      f.push_back(static_cast<bool>(t.filled(a, b)));
    }
    mu.push_back(m);
    count.push_back(c);
    filled.push_back(f);
  }
  j["mu"] = mu;
  j["cellCount"] = count;
  j["filledFromNeighbours"] = filled;
  j["droppedPressureRows"] = t.droppedRows;
  return j;
}

}  // namespace wetgran::rheology
