#pragma once
// Ordinary linear least squares y ≈ A b (Eigen, column-pivoted QR), with the
// covariance s² (AᵀA)⁻¹, s² = |r|²/(n - k): the textbook estimate for independent
// errors of equal variance. Weighted least squares with known standard errors σ_i of
// y_i: rows scaled by 1/σ_i, covariance (AᵀWA)⁻¹ (W = diag 1/σ²) times the Birge
// ratio² χ²/(n - k) where that exceeds one (scatter beyond the stated errors widens
// the standard errors; it never narrows them).
#include <Eigen/Core>
#include <limits>
#include <string>

namespace wetgran::rheology {

struct LinearSolution {
  Eigen::VectorXd coefficients;
  Eigen::MatrixXd covariance;
  Eigen::VectorXd residuals;  // y - A b
  double residualVariance = 0.0;  // |y - A b|² / (n - k), unweighted
  Eigen::MatrixXd normalInverse;  // (AᵀA)⁻¹, or (AᵀWA)⁻¹ when weighted
  double reducedChiSquare = std::numeric_limits<double>::quiet_NaN();  // weighted: χ²/(n - k)
};

// Throws std::invalid_argument (naming `what`) if n <= k or A is rank-deficient
// (e.g. all abscissae equal).
LinearSolution solveLinearLeastSquares(const std::string& what, const Eigen::MatrixXd& A,
                                       const Eigen::VectorXd& y);
// The same weighted by 1/σ² (every σ_i finite and > 0, else std::invalid_argument).
LinearSolution solveWeightedLinearLeastSquares(const std::string& what, const Eigen::MatrixXd& A,
                                               const Eigen::VectorXd& y, const Eigen::VectorXd& sigma);

}  // namespace wetgran::rheology
