#pragma once
// The recovery criterion of issue 4: a fitted parameter is within `relative` of the
// true value, or within its reported standard error where that is larger.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rheology/fits/fitResult.hpp"

namespace wetgran::rheology::fixtures {

inline void expectRecovered(const FitResult& fit, const std::string& name, double truth, double relative) {
  const FitParameter& p = fit.parameter(name);
  const double tolerance = std::max(relative * std::abs(truth), p.standardError);
  EXPECT_NEAR(p.value, truth, tolerance) << fit.law << " parameter " << name << " = " << p.value
                                         << " +- " << p.standardError;
  // A standard error that swallowed every error would make the criterion empty.
  EXPECT_LT(p.standardError, 0.1 * std::abs(truth)) << name << " is barely determined";
}

}  // namespace wetgran::rheology::fixtures
