#pragma once
// What every fit reports: parameters with standard errors and covariance, R², the
// residuals, and the range of the data it was fitted to (the range where it holds).
#include <Eigen/Core>
#include <cstddef>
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

// R² = 1 - SS_res/SS_tot of observations y (throws if y is constant).
double coefficientOfDetermination(const std::string& what, const Eigen::VectorXd& y,
                                  const Eigen::VectorXd& residuals);

}  // namespace wetgran::rheology
