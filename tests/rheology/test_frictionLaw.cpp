// |tau| = mu_m p + c (paper Fig. 10): recovery from noisy cells and degenerate input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "recovery.hpp"
#include "rheology/fits/frictionLaw.hpp"
#include "syntheticData.hpp"

using namespace wetgran::rheology;
using fixtures::expectRecovered;

namespace {
struct Line {
  std::vector<double> p, tau;
};
// The paper's wet line: mu_m = 0.14 (dry value), c = 5 Pa, 100 < p < 800 Pa, noise 3 Pa.
Line wetLine(double muM, double c, std::size_t n, double sigma, unsigned seed) {
  fixtures::Noise rng(seed);
  Line l;
  for (std::size_t i = 0; i < n; ++i) {
    const double p = 100.0 + 700.0 * rng.uniform();
    l.p.push_back(p);
    l.tau.push_back(frictionLaw(p, muM, c) + sigma * rng.normal());
  }
  return l;
}
}  // namespace

TEST(FrictionLaw, RecoversFrictionAndCohesion) {
  const Line l = wetLine(0.14, 5.0, 400, 3.0, 11);
  const FitResult f = fitFrictionLaw(l.p, l.tau);
  expectRecovered(f, "muM", 0.14, 0.02);
  expectRecovered(f, "c", 5.0, 0.02);
  EXPECT_GT(f.rSquared, 0.95);
  EXPECT_EQ(f.pointCount, 400u);
  EXPECT_EQ(f.residuals.size(), 400u);
  EXPECT_NEAR(f.residualStandardDeviation, 3.0, 0.3);  // the noise put in
  EXPECT_GT(f.ranges.at(0).min, 100.0);
  EXPECT_LT(f.ranges.at(0).max, 800.0);
  // mu_m and c are anti-correlated on a line through p > 0.
  EXPECT_LT(f.covariance(0, 1), 0.0);
}

TEST(FrictionLaw, DryMaterialWithCohesionFixedAtZero) {
  const Line l = wetLine(0.14, 0.0, 300, 2.0, 12);
  const FitResult f = fitFrictionLaw(l.p, l.tau, {0.0});
  expectRecovered(f, "muM", 0.14, 0.02);
  EXPECT_TRUE(f.parameter("c").fixed);
  EXPECT_EQ(f.value("c"), 0.0);
  EXPECT_EQ(f.covariance(1, 1), 0.0);
}

TEST(FrictionLaw, ExactLineIsExact) {
  const std::vector<double> p{100, 200, 300, 400}, tau{19, 33, 47, 61};  // 0.14 p + 5
  const FitResult f = fitFrictionLaw(p, tau);
  EXPECT_NEAR(f.value("muM"), 0.14, 1e-12);
  EXPECT_NEAR(f.value("c"), 5.0, 1e-9);
  EXPECT_NEAR(f.rSquared, 1.0, 1e-12);
}

TEST(FrictionLaw, DegenerateInputIsRefused) {
  EXPECT_THROW(fitFrictionLaw({100, 200}, {19, 33}), std::invalid_argument);  // too few for 2 + dof
  EXPECT_THROW(fitFrictionLaw({300, 300, 300, 300}, {40, 41, 42, 43}), std::invalid_argument);  // constant p
  EXPECT_THROW(fitFrictionLaw({300, 300, 300}, {40, 41, 42}, {0.0}), std::invalid_argument);
  EXPECT_THROW(fitFrictionLaw({100, 200, 300, 400}, {20, 20, 20, 20}), std::invalid_argument);  // constant tau
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fitFrictionLaw({100, 200, nan, 400}, {19, 33, 47, 61}), std::invalid_argument);
  EXPECT_THROW(fitFrictionLaw({100, -200, 300, 400}, {19, 33, 47, 61}), std::invalid_argument);
  EXPECT_THROW(fitFrictionLaw({100, 200, 300}, {19, 33}), std::invalid_argument);  // lengths
  try {
    fitFrictionLaw({100, -200, 300, 400}, {19, 33, 47, 61});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("negative pressure"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("point 1"), std::string::npos) << e.what();
  }
}
