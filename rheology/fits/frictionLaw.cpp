#include "rheology/fits/frictionLaw.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rheology/fits/linearLeastSquares.hpp"

namespace wetgran::rheology {

FitResult fitFrictionLaw(const std::vector<double>& p, const std::vector<double>& tau,
                         const FrictionFitOptions& options) {
  const std::string what = "friction fit |tau| = mu_m p + c";
  const bool fixC = options.fixedCohesion.has_value();
  checkFitInput(what, {&p, &tau}, {"p", "tau"}, fixC ? 2 : 3);
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (p[i] < 0.0) {
      throw std::invalid_argument(what + ": point " + std::to_string(i) + " has negative pressure p = " +
                                  std::to_string(p[i]) + " Pa; select a window with p >= 0");
    }
    if (tau[i] < 0.0) {
      throw std::invalid_argument(what + ": point " + std::to_string(i) + " has negative |tau|");
    }
  }
  const double c0 = fixC ? *options.fixedCohesion : 0.0;
  Eigen::MatrixXd A(n, fixC ? 1 : 2);
  Eigen::VectorXd y(n);
  for (std::size_t i = 0; i < n; ++i) {
    A(i, 0) = p[i];
    if (!fixC) A(i, 1) = 1.0;
    y(i) = tau[i] - c0;
  }
  LinearSolution s = solveLinearLeastSquares(what, A, y);
  FitWeighting weighting = describeEffectiveSamples(options.effectiveSamples);
  const std::string absent = usableErrors(options.tauError, options.pError, n);
  if (absent.empty()) {
    // Effective variance: the weights depend on mu_m; a few rounds settle it.
    for (int round = 0; round < 20; ++round) {
      const double muM = s.coefficients(0);
      Eigen::VectorXd sigma(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double ep = options.pError.empty() ? 0.0 : options.pError[i];
        sigma(i) = std::sqrt(options.tauError[i] * options.tauError[i] + muM * muM * ep * ep);
      }
      s = solveWeightedLinearLeastSquares(what, A, y, sigma);
      if (std::abs(s.coefficients(0) - muM) <= 1e-12 * std::abs(muM)) break;
    }
    weighting.weighted = true;
    weighting.reducedChiSquare = s.reducedChiSquare;
    weighting.note = "weighted by the cells' time-series errors, 1/(sigma_tau^2 + muM^2 sigma_p^2); chi^2/dof = " +
                     compactNumber(s.reducedChiSquare) +
                     (s.reducedChiSquare > 1.0 ? " (> 1: standard errors scaled up by its square root)" : "");
  } else {
    weighting.note = "unweighted: " + absent;
  }
  if (fixC) {
    // With c fixed, p = const still determines mu_m; but constant data carry no law.
    const auto [lo, hi] = std::minmax_element(p.begin(), p.end());
    if (*hi - *lo <= 1e-12 * std::abs(*hi)) {
      throw std::invalid_argument(what + ": all points have the same pressure; nothing to fit");
    }
  }

  FitResult r;
  r.law = "friction";
  r.formula = "|tau| = muM p + c  (paper Fig. 10)";
  r.residual = "tau [Pa]";
  r.parameters = {{"muM", "", s.coefficients(0), std::sqrt(s.covariance(0, 0)), false},
                  {"c", "Pa", fixC ? c0 : s.coefficients(1), fixC ? 0.0 : std::sqrt(s.covariance(1, 1)), fixC}};
  r.covariance = Eigen::MatrixXd::Zero(2, 2);
  r.covariance.topLeftCorner(s.covariance.rows(), s.covariance.cols()) = s.covariance;
  Eigen::VectorXd tauVec = Eigen::Map<const Eigen::VectorXd>(tau.data(), n);
  r.rSquared = coefficientOfDetermination(what, tauVec, s.residuals);
  r.residualStandardDeviation = std::sqrt(s.residualVariance);
  r.pointCount = n;
  r.residuals.assign(s.residuals.data(), s.residuals.data() + n);
  r.ranges = {rangeOf("p", "Pa", p), rangeOf("tau", "Pa", tau)};
  r.weighting = weighting;
  return r;
}

// ---- flow-rule row (rheology/fits/flowRules.hpp) ----------------------------------

namespace {
double frictionShearStress(const FitResult& f, double p) { return frictionLaw(p, f.value("muM"), f.value("c")); }
std::string frictionLabel(const FitResult& f) {
  return ": μ_m=" + compactNumber(f.value("muM")) + ", c=" + compactNumber(f.value("c")) + " Pa";
}
void frictionRangeWarnings(const FitResult& f, std::vector<std::string>& w) {
  cohesionWarning(f, w);
  if (hasParameter(f, "muM") && f.value("muM") < 0.0) w.push_back(f.law + noteSuffix(f) + ": fitted muM < 0");
}
}  // namespace

const FlowRule frictionFlowRule{"friction", "|tau| = mu_m p + c (paper Fig. 10)", nullptr, &frictionShearStress,
                                &frictionLabel, &frictionRangeWarnings};

}  // namespace wetgran::rheology
