#include "rheology/writers/calibrationJson.hpp"

#include <cmath>
#include <stdexcept>

#include "common/version.hpp"

namespace wetgran::rheology {

namespace {

nlohmann::json matrix(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(std::isfinite(m(i, j)) ? nlohmann::json(m(i, j)) : nlohmann::json());
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json surface(const ResponseSurface& s) {
  nlohmann::json terms = nlohmann::json::object();
  for (std::size_t t = 0; t < s.termNames.size(); ++t) {
    const auto i = static_cast<Eigen::Index>(t);
    terms[s.termNames[t]] = {{"value", s.coefficients(i)}, {"standardError", std::sqrt(s.covariance(i, i))}};
  }
  return {{"terms", surfaceTermsName(s.terms)}, {"coefficients", terms},
          {"residualStandardDeviation", s.residualStandardDeviation}, {"points", s.points}};
}

nlohmann::json point(const CalibrationResult& c, const CalibrationPoint& p, const Eigen::MatrixXd* covariance) {
  nlohmann::json coded = nlohmann::json::object(), physical = nlohmann::json::object();
  for (std::size_t j = 0; j < c.factors.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    coded[c.factors[j].name] = p.x(i);
    physical[c.factors[j].name] = p.physical(i);
  }
  nlohmann::json levels = nlohmann::json::array();
  for (std::size_t q = 0; q < c.levels.size(); ++q) {
    levels.push_back({{"pe", c.levels[q].pe}, {"K", p.K[q]}, {"KStandardError", p.KError[q]},
                      {"alpha", p.alpha[q]}, {"alphaStandardError", p.alphaError[q]}});
  }
  nlohmann::json j = {{"coded", coded}, {"parameters", physical}, {"levels", levels},
                      {"objective", p.objective}, {"rmsLnEta", p.rmsLogEta}};
  if (covariance) {
    nlohmann::json errors = nlohmann::json::object();
    for (std::size_t q = 0; q < c.factors.size(); ++q) {
      const auto i = static_cast<Eigen::Index>(q);
      // null for a factor held on the box's edge (NaN: bounded there, not determined)
      const double v = (*covariance)(i, i);
      errors[c.factors[q].name] = std::isfinite(v) ? nlohmann::json(std::sqrt(v)) : nlohmann::json();
    }
    j["standardErrors"] = errors;
  }
  return j;
}

}  // namespace

nlohmann::json calibrationJson(const CalibrationResult& c, const std::optional<DesignTable>& confirmation,
                               const std::string& commandLine) {
  nlohmann::json j;
  j["version"] = versionString();
  j["command"] = commandLine;
  nlohmann::json factors = nlohmann::json::array();
  for (std::size_t q = 0; q < c.factors.size(); ++q) {
    factors.push_back({{"name", c.factors[q].name}, {"low", c.factors[q].low}, {"high", c.factors[q].high},
                       {"scale", c.factors[q].logScale ? "log" : "linear"}, {"atEdge", static_cast<bool>(c.atEdge[q])}});
  }
  j["factors"] = factors;
  nlohmann::json levels = nlohmann::json::array();
  for (const auto& l : c.levels) {
    levels.push_back({{"pe", l.pe}, {"measuredPoints", l.gammadot.size()},
                      {"measured", {{"K", l.measuredK}, {"alpha", l.measuredAlpha}}},
                      {"design", {{"KMin", l.designKMin}, {"KMax", l.designKMax},
                                  {"alphaMin", l.designAlphaMin}, {"alphaMax", l.designAlphaMax}}},
                      {"surfaceLnK", surface(l.lnK)}, {"surfaceAlpha", surface(l.alpha)}});
  }
  j["levels"] = levels;
  j["measuredPoints"] = c.measuredPoints;
  j["objective"] = "sum over the measured points of [ln eta_g - ln K_p(x) + alpha_p(x) ln gammadot_g]^2";
  j["search"] = {{"gridPointsPerFactor", c.gridPointsPerFactor}, {"levenbergMarquardtIterations", c.iterations}};
  nlohmann::json best = point(c, c.best, &c.covariancePhysical);
  best["covariancePhysical"] = matrix(c.covariancePhysical);
  best["covarianceCoded"] = matrix(c.covarianceCoded);
  best["covarianceCodedData"] = matrix(c.covarianceData);
  best["covarianceCodedSurrogate"] = matrix(c.covarianceSurrogate);
  best["covarianceCodedLocal"] = matrix(c.covarianceLocal);
  j["best"] = best;
  j["parameters"] = best["parameters"];  // what the workflow's confirmation run takes
  nlohmann::json directions = nlohmann::json::array();
  for (const auto& d : c.directions) {
    nlohmann::json v = nlohmann::json::object();
    for (std::size_t q = 0; q < c.factors.size(); ++q) v[c.factors[q].name] = d.coded(static_cast<Eigen::Index>(q));
    directions.push_back({{"coded", v}, {"standardDeviationCoded", d.standardDeviation}, {"separated", d.separated}});
  }
  j["directions"] = directions;
  j["closestDesignPoint"] = point(c, c.closestDesignPoint, nullptr);
  j["closestDesignPoint"]["name"] = c.closestDesignName;
  j["limits"] = c.limits;
  if (confirmation) {
    std::vector<double> K(c.levels.size(), 0.0), alpha(c.levels.size(), 0.0);
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t q = 0; q < c.levels.size(); ++q) {
      const DesignRow* found = nullptr;
      for (const auto& row : confirmation->rows)
        if (std::abs(row.pe - c.levels[q].pe) <= 0.05 * c.levels[q].pe) found = &row;
      if (!found) {
        throw std::invalid_argument(confirmation->file.string() + ": no confirmation row at p_e = " +
                                    std::to_string(c.levels[q].pe) + " Pa");
      }
      if ((found->x - c.best.x).norm() > 1e-6) {
        throw std::invalid_argument(confirmation->file.string() + ":" + std::to_string(found->line) +
                                    ": the confirmation run is not at the proposed point (run the campaign again)");
      }
      K[q] = found->K;
      alpha[q] = found->alpha;
      const double sK = std::hypot(c.best.KError[q], found->KError), sA = std::hypot(c.best.alphaError[q], found->alphaError);
      rows.push_back({{"pe", c.levels[q].pe}, {"K", found->K}, {"KStandardError", found->KError},
                      {"alpha", found->alpha}, {"alphaStandardError", found->alphaError},
                      {"KPredicted", c.best.K[q]}, {"alphaPredicted", c.best.alpha[q]},
                      // deviation from the prediction in units of the combined standard error
                      {"lnKDeviationSigma", std::log(found->K / c.best.K[q]) / (sK / c.best.K[q])},
                      {"alphaDeviationSigma", (found->alpha - c.best.alpha[q]) / sA}});
    }
    const double S = flowCurveObjective(c, K, alpha);
    j["confirmation"] = {{"levels", rows}, {"objective", S},
                         {"rmsLnEta", std::sqrt(S / static_cast<double>(c.measuredPoints))}};
  }
  return j;
}

}  // namespace wetgran::rheology
