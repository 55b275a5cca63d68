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

// Its row of the flow-rule table.
extern const FlowRule powerLawFlowRule;   // eta over gammadot
extern const FlowRule powerLawIFlowRule;  // eta over I

}  // namespace wetgran::rheology
