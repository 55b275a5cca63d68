#pragma once
// Ordinary linear least squares y ≈ A b (Eigen, column-pivoted QR), with the
// covariance s² (AᵀA)⁻¹, s² = |r|²/(n - k): the textbook estimate for independent
// errors of equal variance.
#include <Eigen/Core>
#include <string>

namespace wetgran::rheology {

struct LinearSolution {
  Eigen::VectorXd coefficients;
  Eigen::MatrixXd covariance;
  Eigen::VectorXd residuals;  // y - A b
  double residualVariance = 0.0;
};

// Throws std::invalid_argument (naming `what`) if n <= k or A is rank-deficient
// (e.g. all abscissae equal).
LinearSolution solveLinearLeastSquares(const std::string& what, const Eigen::MatrixXd& A,
                                       const Eigen::VectorXd& y);

}  // namespace wetgran::rheology
