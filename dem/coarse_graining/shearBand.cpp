#include "dem/coarse_graining/shearBand.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace wetgran::dem::cg {

namespace {
constexpr std::size_t parameterCount = 4;  // A, B, R_c, W
constexpr std::size_t minimumPoints = 6;

struct Profile {
  const std::vector<double>* r;
  const std::vector<double>* y;
};

// Residuals of Eq. 21.
int residual(const gsl_vector* p, void* data, gsl_vector* f) {
  const auto* prof = static_cast<const Profile*>(data);
  const double a = gsl_vector_get(p, 0), b = gsl_vector_get(p, 1);
  const double rc = gsl_vector_get(p, 2), w = gsl_vector_get(p, 3);
  for (std::size_t k = 0; k < prof->r->size(); ++k)
    gsl_vector_set(f, k, a + b * std::erf(((*prof->r)[k] - rc) / w) - (*prof->y)[k]);
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* p, void* data, gsl_matrix* jac) {
  const auto* prof = static_cast<const Profile*>(data);
  const double b = gsl_vector_get(p, 1), rc = gsl_vector_get(p, 2), w = gsl_vector_get(p, 3);
  for (std::size_t k = 0; k < prof->r->size(); ++k) {
    const double xi = ((*prof->r)[k] - rc) / w;
    const double g = M_2_SQRTPI * std::exp(-xi * xi);  // d erf(xi) / d xi
    gsl_matrix_set(jac, k, 0, 1.0);
    gsl_matrix_set(jac, k, 1, std::erf(xi));
    gsl_matrix_set(jac, k, 2, -b * g / w);
    gsl_matrix_set(jac, k, 3, -b * g * xi / w);
  }
  return GSL_SUCCESS;
}

// R_c start: where the profile first crosses its mid value, scanning inwards from the
// outer wall (the outer part moves with the wall); W start: a tenth of the gap.
double centreGuess(const std::vector<double>& r, const std::vector<double>& y, double mid) {
  for (std::size_t k = r.size() - 1; k > 0; --k) {
    const double y0 = y[k - 1], y1 = y[k];
    if ((y0 - mid) * (y1 - mid) <= 0.0 && y0 != y1) return r[k - 1] + (mid - y0) / (y1 - y0) * (r[k] - r[k - 1]);
  }
  return 0.5 * (r.front() + r.back());
}

struct WorkspaceDeleter {
  void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};
}  // namespace

ShearBandFit fitShearBand(const std::vector<double>& r, const std::vector<double>& omegaRatio, double z,
                          double rInner, double rOuter, const std::vector<double>& omegaRatioError) {
  if (r.size() != omegaRatio.size()) throw std::invalid_argument("shear-band fit: r and omega differ in length");
  ShearBandFit fit;
  fit.z = z;
  fit.points = r.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fit.A = fit.B = fit.centre = fit.width = nan;
  fit.errorA = fit.errorB = fit.errorCentre = fit.errorWidth = fit.rmsResidual = nan;
  if (r.size() < minimumPoints) return fit;

  const auto [yMin, yMax] = std::minmax_element(omegaRatio.begin(), omegaRatio.end());
  const double a0 = 0.5 * (*yMax + *yMin), b0 = std::max(0.5 * (*yMax - *yMin), 1e-3);
  double start[parameterCount] = {a0, b0, centreGuess(r, omegaRatio, a0), 0.1 * (rOuter - rInner)};

  const gsl_multifit_nlinear_type* type = gsl_multifit_nlinear_trust;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();  // LM
  std::unique_ptr<gsl_multifit_nlinear_workspace, WorkspaceDeleter> work(
      gsl_multifit_nlinear_alloc(type, &params, r.size(), parameterCount));
  Profile prof{&r, &omegaRatio};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residual;
  fdf.df = jacobian;
  fdf.fvv = nullptr;
  fdf.n = r.size();
  fdf.p = parameterCount;
  fdf.params = &prof;
  gsl_vector_view x0 = gsl_vector_view_array(start, parameterCount);
  fit.weighted = omegaRatioError.size() == r.size() &&
                 std::all_of(omegaRatioError.begin(), omegaRatioError.end(),
                             [](double e) { return std::isfinite(e) && e > 0.0; });
  std::vector<double> weights;
  for (double e : omegaRatioError) weights.push_back(1.0 / (e * e));
  if (fit.weighted) {
    gsl_vector_view w = gsl_vector_view_array(weights.data(), weights.size());
    gsl_multifit_nlinear_winit(&x0.vector, &w.vector, &fdf, work.get());
  } else {
    gsl_multifit_nlinear_init(&x0.vector, &fdf, work.get());
  }

  // GSL's own handler aborts the program; a failed fit must only mark its row.
  gsl_error_handler_t* previous = gsl_set_error_handler_off();
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(200, 1e-10, 1e-10, 1e-10, nullptr, nullptr, &info, work.get());
  gsl_matrix* jac = gsl_multifit_nlinear_jac(work.get());
  gsl_matrix* covar = gsl_matrix_alloc(parameterCount, parameterCount);
  const int covStatus = gsl_multifit_nlinear_covar(jac, 0.0, covar);
  gsl_set_error_handler(previous);

  const gsl_vector* x = gsl_multifit_nlinear_position(work.get());
  const gsl_vector* f = gsl_multifit_nlinear_residual(work.get());  // sqrt(w) times the residual when weighted
  double chi2 = 0.0;
  gsl_blas_ddot(f, f, &chi2);
  const double dof = static_cast<double>(r.size() - parameterCount);
  const double birge = std::sqrt(std::max(chi2 / dof, 0.0));
  const double scale = fit.weighted ? std::max(birge, 1.0) : birge;
  double p[parameterCount], e[parameterCount];
  for (std::size_t k = 0; k < parameterCount; ++k) {
    p[k] = gsl_vector_get(x, k);
    e[k] = covStatus == GSL_SUCCESS ? scale * std::sqrt(std::max(gsl_matrix_get(covar, k, k), 0.0)) : nan;
  }
  gsl_matrix_free(covar);
  // erf is odd: (B, W) and (-B, -W) are the same curve; report W > 0.
  if (p[3] < 0.0) {
    p[3] = -p[3];
    p[1] = -p[1];
  }
  fit.A = p[0];
  fit.B = p[1];
  fit.centre = p[2];
  fit.width = p[3];
  fit.errorA = e[0];
  fit.errorB = e[1];
  fit.errorCentre = e[2];
  fit.errorWidth = e[3];
  // Of omega/Omega itself: a weighted fit's chi^2 is of the weighted residuals.
  double squares = chi2;
  if (fit.weighted) {
    squares = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const double d = p[0] + p[1] * std::erf((r[k] - p[2]) / p[3]) - omegaRatio[k];
      squares += d * d;
    }
  }
  fit.rmsResidual = std::sqrt(squares / static_cast<double>(r.size()));
  bool finite = true;
  for (double v : p) finite = finite && std::isfinite(v);
  if (status != GSL_SUCCESS || !finite)
    fit.status = ShearBandStatus::notConverged;
  else if (fit.centre < rInner || fit.centre > rOuter)
    fit.status = ShearBandStatus::outsideGap;
  else
    fit.status = ShearBandStatus::converged;
  return fit;
}

}  // namespace wetgran::dem::cg
