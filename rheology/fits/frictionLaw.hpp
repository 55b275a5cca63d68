#pragma once
// Macroscopic friction and cohesion (paper Fig. 10): |tau| = mu_m p + c, a straight
// line through the (p, |tau|) cloud of the flowing cells, fitted by linear least
// squares in |tau| (Eigen). Dry material: c fixed at 0 (paper: mu_m = 0.14 for
// mu_C = 0.01); wet material: c > 0 (paper: c ≈ 5 Pa). The pressure window is chosen
// by the point selection (pointSelection.hpp), since the wet data fall below the line
// for p < 100 Pa.
//
// Weighted (issue 10 item 5) where every point has a time-series error of |tau| (fields
// format 3): the effective-variance model (Orear 1982) for errors in both |tau| and p,
// sigma_i^2 = sigma_tau,i^2 + mu_m^2 sigma_p,i^2, iterated with mu_m to convergence. The
// errors of |tau| and p of a cell are treated as independent; they come from the same
// stress and fluctuate together, so this overstates sigma_i where they are positively
// correlated (a conservative weight). Without errors (fields format 1-2, cells.csv, or a
// point without one) the fit is unweighted and says so (FitResult::weighting).
#include <optional>
#include <vector>

#include "rheology/fits/fitResult.hpp"
#include "rheology/fits/flowRules.hpp"

namespace wetgran::rheology {

inline double frictionLaw(double p, double muM, double cohesion) { return muM * p + cohesion; }

struct FrictionFitOptions {
  std::optional<double> fixedCohesion;  // [Pa]; e.g. 0 for dry material
  // Standard errors of |tau| and p [Pa] per point (empty: none; pError empty: p exact),
  // and the effective numbers of independent samples, reported with the fit.
  std::vector<double> tauError, pError, effectiveSamples;
};

// Parameters "muM" and "c" [Pa]. Throws std::invalid_argument on too few points,
// non-finite values, negative pressure or |tau|, or constant pressure.
FitResult fitFrictionLaw(const std::vector<double>& p, const std::vector<double>& tau,
                         const FrictionFitOptions& options = {});

// Its row of the flow-rule table.
extern const FlowRule frictionFlowRule;

}  // namespace wetgran::rheology
