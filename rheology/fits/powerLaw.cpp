#include "rheology/fits/powerLaw.hpp"

#include <cmath>
#include <stdexcept>

#include "rheology/fits/linearLeastSquares.hpp"

namespace wetgran::rheology {

FitResult fitPowerLaw(const std::vector<double>& x, const std::vector<double>& eta,
                      const PowerLawFitOptions& options) {
  const bool inI = options.variable == "I";
  if (!inI && options.variable != "gammadot") {
    throw std::invalid_argument("power-law fit: variable must be 'gammadot' or 'I', not '" +
                                options.variable + "'");
  }
  const std::string what = inI ? "power-law fit eta = K (I/IRef)^-alpha"
                               : "power-law fit eta = K (gammadot/gammaDotRef)^-alpha";
  checkFitInput(what, {&x, &eta}, {options.variable, "eta"}, 3);
  if (!(options.reference > 0.0)) throw std::invalid_argument(what + ": the reference must be > 0");
  const std::size_t n = x.size();
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd y(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(x[i] > 0.0) || !(eta[i] > 0.0)) {
      throw std::invalid_argument(what + ": point " + std::to_string(i) + " has " + options.variable +
                                  " = " + std::to_string(x[i]) + ", eta = " + std::to_string(eta[i]) +
                                  "; a power law needs both > 0");
    }
    A(i, 0) = 1.0;
    A(i, 1) = -std::log(x[i] / options.reference);
    y(i) = std::log(eta[i]);
  }
  const LinearSolution s = solveLinearLeastSquares(what, A, y);
  const double K = std::exp(s.coefficients(0));
  // d K = K d(ln K): first-order propagation of the covariance.
  Eigen::Matrix2d G;
  G << K, 0.0, 0.0, 1.0;
  const Eigen::Matrix2d cov = G * s.covariance * G.transpose();

  FitResult r;
  r.law = inI ? "powerLawI" : "powerLaw";
  r.formula = inI ? "eta = K (I/IRef)^-alpha  (paper Figs. 3, 11-12)"
                  : "eta = K (gammadot/gammaDotRef)^-alpha  (paper Eq. 2)";
  r.residual = "ln(eta)";
  r.parameters = {{"K", "Pa s", K, std::sqrt(cov(0, 0)), false},
                  {"alpha", "", s.coefficients(1), std::sqrt(cov(1, 1)), false},
                  {inI ? "IRef" : "gammaDotRef", inI ? "" : "1/s", options.reference, 0.0, true}};
  r.covariance = Eigen::MatrixXd::Zero(3, 3);
  r.covariance.topLeftCorner(2, 2) = cov;
  r.rSquared = coefficientOfDetermination(what, y, s.residuals);
  r.residualStandardDeviation = std::sqrt(s.residualVariance);
  r.pointCount = n;
  r.residuals.assign(s.residuals.data(), s.residuals.data() + n);
  r.ranges = {rangeOf(options.variable, inI ? "" : "1/s", x), rangeOf("eta", "Pa s", eta)};
  return r;
}

void stressFallsWithRateWarning(const FitResult& f, const std::string& alphaName, const std::string& where,
                                std::vector<std::string>& w) {
  const FitParameter& a = f.parameter(alphaName);
  if (!(a.value > 1.0)) return;
  w.push_back(f.law + noteSuffix(f) + ": " + alphaName + " = " + compactNumber(a.value) + " +- " +
              compactNumber(a.standardError) + " > 1" + (where.empty() ? "" : " for " + where) +
              ": the shear stress tau = eta gammadot ~ gammadot^(1 - alpha) falls as the strain rate rises "
              "(paper Eq. 2). Such a flow rule is ill-posed as a continuum model: a layer that shears faster "
              "carries less stress, so a shear band narrows to one cell and the OpenFOAM solution depends on "
              "the mesh (or does not converge). Use it to describe the measured flow curve, not to predict a flow; "
              "a law whose stress rises with the rate (muI) is well-posed");
}

// ---- flow-rule rows (rheology/fits/flowRules.hpp) ---------------------------------

namespace {
double viscosityOverStrainRate(const FitResult& f, double gammadot) {
  return powerLaw(gammadot, f.value("K"), f.value("alpha"), f.value("gammaDotRef"));
}
double viscosityOverInertialNumber(const FitResult& f, double I) {
  return powerLaw(I, f.value("K"), f.value("alpha"), f.value("IRef"));
}
std::string powerLawLabel(const FitResult& f) {
  return ": K=" + compactNumber(f.value("K")) + ", α=" + compactNumber(f.value("alpha"));
}
void powerLawRangeWarnings(const FitResult& f, std::vector<std::string>& w) {
  if (f.value("alpha") < 0.0) {
    w.push_back(f.law + noteSuffix(f) + ": alpha < 0 (shear thickening), outside the paper's laws");
  }
  stressFallsWithRateWarning(f, "alpha", "", w);
}
}  // namespace

const FlowRule powerLawFlowRule{"powerLaw", "eta = K (gammadot/gammaDotRef)^-alpha (paper Eq. 2)",
                                &viscosityOverStrainRate, nullptr, &powerLawLabel, &powerLawRangeWarnings};
const FlowRule powerLawIFlowRule{"powerLawI", "eta = K (I/IRef)^-alpha (paper Figs. 3, 11-12)",
                                 &viscosityOverInertialNumber, nullptr, &powerLawLabel, &powerLawRangeWarnings};

}  // namespace wetgran::rheology
