#pragma once
// Piecewise power law with fitted break points, for the paper's three regimes of dry
// sand (section 2: eta ∝ gammadot^-1.1, ^-1.7, ^-1.2 at low, medium, high rates):
//   ln eta = ln K_1 - alpha_1 u + sum_j (alpha_j - alpha_{j+1}) max(0, u - ln x_j),
// u = ln(x / x_ref): continuous in eta, slopes -alpha_k between the breaks x_j.
// Fitted in two steps: a scan over break positions (each a linear least-squares
// problem, Eigen), then Levenberg-Marquardt (GSL) over all parameters including the
// breaks, which gives their standard errors.
#include <string>
#include <vector>

#include "rheology/fits/fitResult.hpp"
#include "rheology/fits/flowRules.hpp"

namespace wetgran::rheology {

struct PiecewisePowerLawFitOptions {
  std::size_t breaks = 2;             // number of break points (1 or 2 in practice)
  std::size_t minPointsPerSegment = 4;
  std::string variable = "gammadot";  // or "I"
  double reference = 1.0;
};

// Parameters "K1".."K<m+1>" [Pa s] (prefactor of each segment at x_ref), "alpha1"..,
// "break1".. (x at the breaks, unit of x). Throws std::invalid_argument on too few
// points per segment, non-positive or non-finite values.
FitResult fitPiecewisePowerLaw(const std::vector<double>& x, const std::vector<double>& eta,
                               const PiecewisePowerLawFitOptions& options = {});

// Evaluates a fitted piecewise power law at x.
double piecewisePowerLaw(const FitResult& fit, double x);

// Its row of the flow-rule table.
extern const FlowRule piecewisePowerLawFlowRule;

}  // namespace wetgran::rheology
