#pragma once
// A response surface (Box & Wilson 1951; Montgomery, "Design and Analysis of
// Experiments", ch. 11): a low-order polynomial y(x) = sum_j b_j t_j(x) in the coded
// factors x in [-1, 1]^k of a design, fitted by ordinary least squares
// (rheology/fits/linearLeastSquares: covariance s^2 (A^T A)^-1). The calibration
// (rheology/calibration/calibration.hpp) fits one per flow-curve parameter and p_e
// level (ln K, alpha) and searches it instead of the DEM: the surrogate.
//
// Which terms a design can carry is the design's business: a 2^(k-1) half fraction plus
// a centre point measures the k main effects and one curvature (the centre against the
// corners' mean; the k pure quadratics are aliased with each other there), so its terms
// are "linear+curvature"; a central-composite design carries the full "quadratic". A
// term set the design cannot separate is refused with the terms named.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace wetgran::rheology {

// The term sets: "linear" (1, x_i), "linear+curvature" (1, x_i, sum_i x_i^2),
// "interactions" (1, x_i, x_i x_j), "quadratic" (1, x_i, x_i x_j, x_i^2).
enum class SurfaceTerms { linear, linearCurvature, interactions, quadratic };
SurfaceTerms parseSurfaceTerms(const std::string& text);  // throws, naming the allowed values
std::string surfaceTermsName(SurfaceTerms terms);

struct ResponseSurface {
  SurfaceTerms terms = SurfaceTerms::linear;
  std::size_t factors = 0;
  std::vector<std::string> termNames;  // "1", "x_mu_c", "x_mu_c*x_vb_nl", "sum x^2", ...
  Eigen::VectorXd coefficients;
  Eigen::MatrixXd covariance;      // of the coefficients, s^2 (A^T A)^-1
  double residualStandardDeviation = 0.0;  // s, the design points' scatter about the surface
  std::size_t points = 0;

  // t(x): the term values at x (size termNames).
  Eigen::VectorXd termValues(const Eigen::VectorXd& x) const;
  // dt/dx: terms x factors.
  Eigen::MatrixXd termGradient(const Eigen::VectorXd& x) const;
  double value(const Eigen::VectorXd& x) const { return termValues(x).dot(coefficients); }
  Eigen::VectorXd gradient(const Eigen::VectorXd& x) const;
  // Variance of the fitted surface at x from its coefficients' covariance, t^T C t.
  double variance(const Eigen::VectorXd& x) const;
  // Variance of one new run at x about the truth: the surface's plus the design points'
  // scatter about it, t^T C t + s^2 (the prediction interval; a DEM run at x scatters as
  // the design's runs did).
  double predictionVariance(const Eigen::VectorXd& x) const {
    return variance(x) + residualStandardDeviation * residualStandardDeviation;
  }
};

// The terms of `terms` for `factorNames` (their names in termNames).
std::vector<std::string> surfaceTermNames(SurfaceTerms terms, const std::vector<std::string>& factorNames);

// Fits y_i at the coded points x_i (rows of `x`, one column per factor). `what` names
// the response in errors. Throws std::invalid_argument if there are no more points than
// terms (no residual to estimate the scatter from) or the design cannot separate the
// terms (e.g. "quadratic" on a half fraction).
ResponseSurface fitResponseSurface(const std::string& what, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                   SurfaceTerms terms, const std::vector<std::string>& factorNames);

}  // namespace wetgran::rheology
