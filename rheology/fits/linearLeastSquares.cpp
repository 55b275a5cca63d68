#include "rheology/fits/linearLeastSquares.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>

namespace wetgran::rheology {

LinearSolution solveLinearLeastSquares(const std::string& what, const Eigen::MatrixXd& A,
                                       const Eigen::VectorXd& y) {
  const Eigen::Index n = A.rows(), k = A.cols();
  if (n <= k) {
    throw std::invalid_argument(what + ": too few points (" + std::to_string(n) + ") for " +
                                std::to_string(k) + " parameters");
  }
  // Scale the columns to unit norm so that the rank decision does not depend on units.
  Eigen::VectorXd scale = A.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < k; ++j) {
    if (!(scale(j) > 0.0)) {
      throw std::invalid_argument(what + ": degenerate data (a model term is zero at every point)");
    }
  }
  const Eigen::MatrixXd As = A * scale.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(As);
  qr.setThreshold(1e-10);
  if (qr.rank() < k) {
    throw std::invalid_argument(what +
                                ": degenerate data (the abscissae do not vary enough to "
                                "separate the parameters, e.g. all points at one value)");
  }
  LinearSolution s;
  const Eigen::VectorXd bs = qr.solve(y);
  s.coefficients = bs.cwiseQuotient(scale);
  s.residuals = y - A * s.coefficients;
  s.residualVariance = s.residuals.squaredNorm() / static_cast<double>(n - k);
  const Eigen::MatrixXd normalInverse = (As.transpose() * As).inverse();
  s.normalInverse = scale.cwiseInverse().asDiagonal() * normalInverse * scale.cwiseInverse().asDiagonal();
  s.covariance = s.residualVariance * s.normalInverse;
  return s;
}

LinearSolution solveWeightedLinearLeastSquares(const std::string& what, const Eigen::MatrixXd& A,
                                               const Eigen::VectorXd& y, const Eigen::VectorXd& sigma) {
  if (sigma.size() != y.size() || !sigma.allFinite() || !(sigma.array() > 0.0).all()) {
    throw std::invalid_argument(what + ": a weighted fit needs a finite standard error > 0 for every point");
  }
  const Eigen::VectorXd w = sigma.cwiseInverse();
  LinearSolution s = solveLinearLeastSquares(what, w.asDiagonal() * A, w.cwiseProduct(y));
  s.reducedChiSquare = s.residualVariance;  // of the weighted residuals
  s.covariance = std::max(s.reducedChiSquare, 1.0) * s.normalInverse;
  s.residuals = y - A * s.coefficients;
  s.residualVariance = s.residuals.squaredNorm() / static_cast<double>(A.rows() - A.cols());
  return s;
}

}  // namespace wetgran::rheology
