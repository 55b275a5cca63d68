#include "rheology/fits/nonlinearLeastSquares.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace wetgran::rheology {
namespace {

// GSL calls back with gsl_vector/gsl_matrix; these copy to and from Eigen.
Eigen::VectorXd toEigen(const gsl_vector* v) {
  Eigen::VectorXd out(v->size);
  for (std::size_t i = 0; i < v->size; ++i) out(i) = gsl_vector_get(v, i);
  return out;
}

int residualCallback(const gsl_vector* x, void* data, gsl_vector* f) {
  const auto* problem = static_cast<const NonlinearProblem*>(data);
  Eigen::VectorXd r(problem->points);
  problem->residual(toEigen(x), r);
  // GSL minimises |f|² with f = model - y; the sign does not change the solution.
  for (std::size_t i = 0; i < problem->points; ++i) {
    if (!std::isfinite(r(i))) return GSL_EDOM;
    gsl_vector_set(f, i, r(i));
  }
  return GSL_SUCCESS;
}

int jacobianCallback(const gsl_vector* x, void* data, gsl_matrix* J) {
  const auto* problem = static_cast<const NonlinearProblem*>(data);
  Eigen::MatrixXd jac(problem->points, x->size);
  problem->jacobian(toEigen(x), jac);
  for (std::size_t i = 0; i < problem->points; ++i) {
    for (std::size_t j = 0; j < x->size; ++j) gsl_matrix_set(J, i, j, jac(i, j));
  }
  return GSL_SUCCESS;
}

}  // namespace

NonlinearSolution solveNonlinearLeastSquares(const std::string& what, const NonlinearProblem& problem,
                                             const Eigen::VectorXd& start, std::size_t maxIterations) {
  const std::size_t n = problem.points, k = static_cast<std::size_t>(start.size());
  if (n <= k) {
    throw std::invalid_argument(what + ": too few points (" + std::to_string(n) + ") for " +
                                std::to_string(k) + " parameters");
  }
  gsl_set_error_handler_off();  // report through exceptions, never abort()

  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.trs = gsl_multifit_nlinear_trs_lm;
  params.scale = gsl_multifit_nlinear_scale_more;  // invariant to parameter units
  std::unique_ptr<gsl_multifit_nlinear_workspace, decltype(&gsl_multifit_nlinear_free)> work(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, k), gsl_multifit_nlinear_free);
  if (!work) throw std::runtime_error(what + ": cannot allocate the GSL workspace");

  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residualCallback;
  fdf.df = jacobianCallback;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = k;
  fdf.params = const_cast<NonlinearProblem*>(&problem);

  std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)> x0(gsl_vector_alloc(k), gsl_vector_free);
  for (std::size_t j = 0; j < k; ++j) gsl_vector_set(x0.get(), j, start(j));
  if (gsl_multifit_nlinear_init(x0.get(), &fdf, work.get()) != GSL_SUCCESS) {
    throw std::invalid_argument(what + ": the model is not finite at the starting point");
  }
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(maxIterations, 1e-10, 1e-10, 1e-12, nullptr,
                                                 nullptr, &info, work.get());
  if (status == GSL_EMAXITER) {
    throw std::invalid_argument(what + ": Levenberg-Marquardt did not converge in " +
                                std::to_string(maxIterations) + " iterations");
  }
  if (status != GSL_SUCCESS && status != GSL_ENOPROG) {
    throw std::invalid_argument(what + ": Levenberg-Marquardt failed: " + gsl_strerror(status));
  }

  NonlinearSolution s;
  s.parameters = toEigen(gsl_multifit_nlinear_position(work.get()));
  s.residuals.resize(n);
  problem.residual(s.parameters, s.residuals);
  s.iterations = gsl_multifit_nlinear_niter(work.get());
  s.residualVariance = s.residuals.squaredNorm() / static_cast<double>(n - k);

  double rcond = 0.0;
  gsl_multifit_nlinear_rcond(&rcond, work.get());
  if (!(rcond > 1e-12)) {
    throw std::invalid_argument(what +
                                ": the parameters cannot be separated by these data (singular "
                                "Jacobian; the data span too small a range or are constant)");
  }
  std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)> covar(gsl_matrix_alloc(k, k), gsl_matrix_free);
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(work.get()), 0.0, covar.get());
  s.covariance.resize(k, k);
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) s.covariance(i, j) = s.residualVariance * gsl_matrix_get(covar.get(), i, j);
  }
  return s;
}

}  // namespace wetgran::rheology
