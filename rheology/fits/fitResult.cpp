#include "rheology/fits/fitResult.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wetgran::rheology {

const FitParameter& FitResult::parameter(const std::string& name) const {
  for (const auto& p : parameters) {
    if (p.name == name) return p;
  }
  throw std::out_of_range("fit '" + law + "' has no parameter '" + name + "'");
}

DataRange rangeOf(const std::string& variable, const std::string& unit,
                  const std::vector<double>& values) {
  DataRange r{variable, unit, 0.0, 0.0};
  if (!values.empty()) {
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    r.min = *lo;
    r.max = *hi;
  }
  return r;
}

void checkFitInput(const std::string& what, const std::vector<const std::vector<double>*>& columns,
                   const std::vector<std::string>& names, std::size_t minimum) {
  const std::size_t n = columns.front()->size();
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c]->size() != n) {
      throw std::invalid_argument(what + ": column '" + names[c] + "' has " +
                                  std::to_string(columns[c]->size()) + " values, '" + names[0] +
                                  "' has " + std::to_string(n));
    }
  }
  if (n < minimum) {
    throw std::invalid_argument(what + ": too few points (" + std::to_string(n) +
                                "); this fit needs at least " + std::to_string(minimum));
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite((*columns[c])[i])) {
        throw std::invalid_argument(what + ": point " + std::to_string(i) + " has a non-finite '" +
                                    names[c] + "' (" + std::to_string((*columns[c])[i]) +
                                    "); flag or remove such cells before fitting");
      }
    }
  }
}

double coefficientOfDetermination(const std::string& what, const Eigen::VectorXd& y,
                                  const Eigen::VectorXd& residuals) {
  const double mean = y.mean();
  const double total = (y.array() - mean).square().sum();
  if (!(total > 1e-300) || (y.array() - mean).abs().maxCoeff() <= 1e-12 * std::abs(mean)) {
    throw std::invalid_argument(what + ": the data are constant; there is nothing to fit");
  }
  return 1.0 - residuals.squaredNorm() / total;
}

}  // namespace wetgran::rheology

namespace wetgran::rheology {

std::string usableErrors(const std::vector<double>& yError, const std::vector<double>& xError, std::size_t points) {
  if (yError.empty()) return "the inputs carry no time-series errors (fields format 1-2 or cells.csv)";
  if (yError.size() != points || (!xError.empty() && xError.size() != points)) return "errors and points differ in number";
  std::size_t missing = 0;
  for (std::size_t i = 0; i < points; ++i) {
    const bool y = std::isfinite(yError[i]) && yError[i] > 0.0;
    const bool x = xError.empty() || (std::isfinite(xError[i]) && xError[i] >= 0.0);
    missing += !(y && x);
  }
  if (missing == 0) return "";
  return std::to_string(missing) + " of the " + std::to_string(points) +
         " points have no time-series error (too few blocks in their cell, or an input without errors)";
}

FitWeighting describeEffectiveSamples(const std::vector<double>& effectiveSamples) {
  FitWeighting w;
  std::vector<double> n;
  for (double v : effectiveSamples)
    if (std::isfinite(v) && v > 0.0) n.push_back(v);
  w.effectiveSampleCells = n.size();
  if (n.empty()) return w;
  std::sort(n.begin(), n.end());
  const std::size_t m = n.size();
  w.medianEffectiveSamples = m % 2 ? n[m / 2] : 0.5 * (n[m / 2 - 1] + n[m / 2]);
  w.totalEffectiveSamples = 0.0;
  for (double v : n) w.totalEffectiveSamples += v;
  return w;
}

}  // namespace wetgran::rheology
