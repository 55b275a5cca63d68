#pragma once
// Nonlinear least squares by Levenberg-Marquardt (GSL gsl_multifit_nlinear, trust
// region with the LM step, geodesic acceleration off), with analytic Jacobians.
// The covariance is s² (JᵀJ)⁻¹ at the solution, s² = χ²/(n - k).
#include <Eigen/Core>
#include <functional>
#include <string>

namespace wetgran::rheology {

struct NonlinearProblem {
  std::size_t points = 0;
  // residual(x, r): r_i = y_i - model_i(x), size `points`
  std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& r)> residual;
  // jacobian(x, J): J_ij = d r_i / d x_j, points x parameters
  std::function<void(const Eigen::VectorXd& x, Eigen::MatrixXd& J)> jacobian;
};

struct NonlinearSolution {
  Eigen::VectorXd parameters;
  Eigen::MatrixXd covariance;
  Eigen::VectorXd residuals;
  double residualVariance = 0.0;
  std::size_t iterations = 0;
};

// Throws std::invalid_argument naming `what` if n <= k, if LM does not converge in
// `maxIterations`, or if JᵀJ is singular at the solution (parameters not identifiable).
NonlinearSolution solveNonlinearLeastSquares(const std::string& what, const NonlinearProblem& problem,
                                             const Eigen::VectorXd& start, std::size_t maxIterations = 500);

}  // namespace wetgran::rheology
