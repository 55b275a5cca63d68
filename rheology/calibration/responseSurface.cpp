#include "rheology/calibration/responseSurface.hpp"

#include <cmath>
#include <stdexcept>

#include "rheology/fits/linearLeastSquares.hpp"

namespace wetgran::rheology {

SurfaceTerms parseSurfaceTerms(const std::string& text) {
  if (text == "linear") return SurfaceTerms::linear;
  if (text == "linear+curvature") return SurfaceTerms::linearCurvature;
  if (text == "interactions") return SurfaceTerms::interactions;
  if (text == "quadratic") return SurfaceTerms::quadratic;
  throw std::invalid_argument("response surface terms '" + text +
                              "': allowed are linear, linear+curvature, interactions, quadratic");
}

std::string surfaceTermsName(SurfaceTerms terms) {
  switch (terms) {
    case SurfaceTerms::linear: return "linear";
    case SurfaceTerms::linearCurvature: return "linear+curvature";
    case SurfaceTerms::interactions: return "interactions";
    case SurfaceTerms::quadratic: return "quadratic";
  }
  return "?";
}

namespace {

bool hasInteractions(SurfaceTerms t) { return t == SurfaceTerms::interactions || t == SurfaceTerms::quadratic; }

}  // namespace

std::vector<std::string> surfaceTermNames(SurfaceTerms terms, const std::vector<std::string>& f) {
  std::vector<std::string> names{"1"};
  for (const auto& n : f) names.push_back("x_" + n);
  if (hasInteractions(terms)) {
    for (std::size_t i = 0; i < f.size(); ++i)
      for (std::size_t j = i + 1; j < f.size(); ++j) names.push_back("x_" + f[i] + "*x_" + f[j]);
  }
  if (terms == SurfaceTerms::quadratic) {
    for (const auto& n : f) names.push_back("x_" + n + "^2");
  }
  if (terms == SurfaceTerms::linearCurvature) names.push_back("sum x^2");
  return names;
}

Eigen::VectorXd ResponseSurface::termValues(const Eigen::VectorXd& x) const {
  Eigen::VectorXd t(termNames.size());
  Eigen::Index m = 0;
  t(m++) = 1.0;
  for (std::size_t i = 0; i < factors; ++i) t(m++) = x(i);
  if (hasInteractions(terms)) {
    for (std::size_t i = 0; i < factors; ++i)
      for (std::size_t j = i + 1; j < factors; ++j) t(m++) = x(i) * x(j);
  }
  if (terms == SurfaceTerms::quadratic) {
    for (std::size_t i = 0; i < factors; ++i) t(m++) = x(i) * x(i);
  }
  if (terms == SurfaceTerms::linearCurvature) t(m++) = x.squaredNorm();
  return t;
}

Eigen::MatrixXd ResponseSurface::termGradient(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(termNames.size(), factors);
  Eigen::Index m = 1;
  for (std::size_t i = 0; i < factors; ++i) g(m++, i) = 1.0;
  if (hasInteractions(terms)) {
    for (std::size_t i = 0; i < factors; ++i)
      for (std::size_t j = i + 1; j < factors; ++j) {
        g(m, i) = x(j);
        g(m, j) = x(i);
        ++m;
      }
  }
  if (terms == SurfaceTerms::quadratic) {
    for (std::size_t i = 0; i < factors; ++i) g(m++, i) = 2.0 * x(i);
  }
  if (terms == SurfaceTerms::linearCurvature) g.row(m++) = 2.0 * x.transpose();
  return g;
}

Eigen::VectorXd ResponseSurface::gradient(const Eigen::VectorXd& x) const {
  return termGradient(x).transpose() * coefficients;
}

double ResponseSurface::variance(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd t = termValues(x);
  return t.dot(covariance * t);
}

ResponseSurface fitResponseSurface(const std::string& what, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                   SurfaceTerms terms, const std::vector<std::string>& factorNames) {
  if (static_cast<std::size_t>(x.cols()) != factorNames.size() || x.rows() != y.size()) {
    throw std::invalid_argument(what + ": the design has " + std::to_string(x.cols()) + " factors and " +
                                std::to_string(x.rows()) + " points for " + std::to_string(y.size()) +
                                " responses and " + std::to_string(factorNames.size()) + " factor names");
  }
  if (!x.allFinite() || !y.allFinite()) throw std::invalid_argument(what + ": a design point or response is not finite");
  ResponseSurface s;
  s.terms = terms;
  s.factors = factorNames.size();
  s.termNames = surfaceTermNames(terms, factorNames);
  s.points = static_cast<std::size_t>(x.rows());
  Eigen::MatrixXd A(x.rows(), static_cast<Eigen::Index>(s.termNames.size()));
  for (Eigen::Index i = 0; i < x.rows(); ++i) A.row(i) = s.termValues(x.row(i).transpose()).transpose();
  const std::string context = what + " (response surface '" + surfaceTermsName(terms) + "', " +
                              std::to_string(s.termNames.size()) + " terms, " + std::to_string(x.rows()) +
                              " design points)";
  LinearSolution fit;
  try {
    fit = solveLinearLeastSquares(context, A, y);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) +
                                "; a 2^(k-1) design with a centre point carries 'linear+curvature', a "
                                "central-composite one 'quadratic' (docs/calibration.md)");
  }
  s.coefficients = fit.coefficients;
  s.covariance = fit.covariance;
  s.residualStandardDeviation = std::sqrt(fit.residualVariance);
  return s;
}

}  // namespace wetgran::rheology
