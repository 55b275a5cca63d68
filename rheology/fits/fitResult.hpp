#pragma once
// What every fit reports: parameters with standard errors and covariance, R², the
// residuals, and the range of the data it was fitted to (the range where it holds).
#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace wetgran::rheology {

struct FitParameter {
  std::string name;         // the flowRule / paper name: muS, mu2, I0, c, K, alpha, ...
  std::string unit;         // "" for dimensionless
  double value = 0.0;
  double standardError = 0.0;  // 0 for a fixed parameter
  bool fixed = false;
};

struct DataRange {
  std::string variable;  // "I", "p", "gammadot", ...
  std::string unit;
  double min = 0.0;
  double max = 0.0;
};

// How a fit's standard errors came about (weighted fits of DEM cells, issue 10 item 5).
struct FitWeighting {
  bool weighted = false;
  std::string note;  // one line for the report: the weights, or why there are none
  double reducedChiSquare = std::numeric_limits<double>::quiet_NaN();  // weighted: χ²/(n - k)
  // The effective numbers of independent samples (time series) of the points' |tau|:
  // how many points have one, their median and their sum.
  std::size_t effectiveSampleCells = 0;
  double medianEffectiveSamples = std::numeric_limits<double>::quiet_NaN();
  double totalEffectiveSamples = std::numeric_limits<double>::quiet_NaN();
};

struct FitResult {
  std::string law;       // "muI", "friction", "powerLaw", "powerLawI", "piecewisePowerLaw"
  std::string formula;   // human-readable, with the paper's equation
  std::string residual;  // what the residuals are in, e.g. "tau [Pa]", "ln(eta)"
  std::vector<FitParameter> parameters;
  Eigen::MatrixXd covariance;  // over `parameters` in their order; zero rows for fixed ones
  double rSquared = 0.0;
  double residualStandardDeviation = 0.0;  // sqrt(chi^2 / (n - free parameters))
  std::size_t pointCount = 0;
  std::vector<double> residuals;
  std::vector<DataRange> ranges;
  std::string note;  // e.g. the pressure level of a rheometer fit
  FitWeighting weighting;  // note empty: a fit that does not weight (rheometer data, other laws)

  const FitParameter& parameter(const std::string& name) const;
  double value(const std::string& name) const { return parameter(name).value; }
};

// Range of `values` as a DataRange.
DataRange rangeOf(const std::string& variable, const std::string& unit,
                  const std::vector<double>& values);

// Common checks on fit input: equal lengths, at least `minimum` points, all finite.
// `what` names the fit in the message, `names` the columns.
void checkFitInput(const std::string& what, const std::vector<const std::vector<double>*>& columns,
                   const std::vector<std::string>& names, std::size_t minimum);

// Why the errors of the points cannot weight a fit ("" if they can): none given, or a
// point whose error of y (yError) is not finite and > 0, or whose error of x (xError,
// may be empty) is not finite and >= 0.
std::string usableErrors(const std::vector<double>& yError, const std::vector<double>& xError, std::size_t points);
// The effective numbers of independent samples of the points, summarised (and the
// caveat that cells are also correlated in space) in a FitWeighting.
FitWeighting describeEffectiveSamples(const std::vector<double>& effectiveSamples);

// R² = 1 - SS_res/SS_tot of observations y (throws if y is constant).
double coefficientOfDetermination(const std::string& what, const Eigen::VectorXd& y,
                                  const Eigen::VectorXd& residuals);

}  // namespace wetgran::rheology
