#pragma once
// Power-law flow rules (paper Eq. 2 and Table 1; Figs. 3, 11-12):
//   eta = K (|gammadot|/gammaDotRef)^-alpha      global, per pressure level
//   eta = K_I (I/I_ref)^-alpha                   local, in the inertial number
// Fitted as the straight line ln eta = ln K - alpha ln(x/x_ref) by linear least
// squares (Eigen). Least squares in ln eta is the right estimator for the scatter of
// these data, which is multiplicative (error bars of constant relative size in the
// paper's log-log Fig. 2), and it weights the decades of shear rate alike.
// K is reported with the unit of eta at x = x_ref, which is how the paper's remark
// that "the units of K depend on alpha" is resolved (gammaDotRef = 1 1/s by default).
#include <cmath>
#include <string>
#include <vector>

#include "rheology/fits/fitResult.hpp"
#include "rheology/fits/flowRules.hpp"

namespace wetgran::rheology {

inline double powerLaw(double x, double K, double alpha, double xRef = 1.0) {
  return K * std::pow(x / xRef, -alpha);
}

struct PowerLawFitOptions {
  std::string variable = "gammadot";  // "gammadot" (law "powerLaw") or "I" (law "powerLawI")
  double reference = 1.0;             // gammaDotRef [1/s] or I_ref [-]
};

// Parameters "K" [Pa s], "alpha", and the fixed reference ("gammaDotRef" [1/s] or
// "IRef"). Throws std::invalid_argument on too few points, non-finite or
// non-positive values, or a constant abscissa.
FitResult fitPowerLaw(const std::vector<double>& x, const std::vector<double>& eta,
                      const PowerLawFitOptions& options = {});

// Paper Eq. 2 with Eq. 1: tau = eta gammadot = K gammadot^(1 - alpha), so for
// alpha > 1 (Table 1 has 1.07-1.11) the shear stress falls as the strain rate rises.
// As a continuum model such a flow rule is ill-posed: a layer that shears faster
// carries less stress, so a shear band narrows without bound (to one cell of the mesh)
// and the flow depends on the mesh. Adds one warning naming `alphaName` of `fit`, its
// value and standard error, and `where` (the range it holds in, "" for all), if > 1.
void stressFallsWithRateWarning(const FitResult& fit, const std::string& alphaName, const std::string& where,
                                std::vector<std::string>& warnings);

// Its row of the flow-rule table.
extern const FlowRule powerLawFlowRule;   // eta over gammadot
extern const FlowRule powerLawIFlowRule;  // eta over I

}  // namespace wetgran::rheology
