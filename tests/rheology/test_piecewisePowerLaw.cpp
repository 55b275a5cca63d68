// Piecewise power law with fitted breaks: the paper's three regimes of dry sand
// (section 2: eta ∝ gammadot^-1.1, ^-1.7, ^-1.2).
#include <gtest/gtest.h>

#include <cmath>

#include "recovery.hpp"
#include "rheology/fits/piecewisePowerLaw.hpp"
#include "syntheticData.hpp"

using namespace wetgran::rheology;
using fixtures::expectRecovered;

namespace {
// Continuous three-segment law with breaks b1, b2.
double threeRegimes(double g, double K1, double a1, double a2, double a3, double b1, double b2) {
  double eta = K1 * std::pow(std::min(g, b1), -a1);
  if (g > b1) eta *= std::pow(std::min(g, b2) / b1, -a2);
  if (g > b2) eta *= std::pow(g / b2, -a3);
  return eta;
}
}  // namespace

TEST(PiecewisePowerLaw, RecoversThreeRegimesOfDrySand) {
  fixtures::Noise rng(31);
  std::vector<double> g, eta;
  // 200 rates over four decades with 1 % scatter: enough that 2 % on the break
  // positions is a 3-sigma criterion.
  for (int k = 0; k < 200; ++k) {
    const double x = 0.1 * std::pow(1e4, k / 199.0);
    g.push_back(x);
    eta.push_back(threeRegimes(x, 800.0, 1.1, 1.7, 1.2, 2.0, 20.0) * (1.0 + 0.01 * rng.normal()));
  }
  const FitResult f = fitPiecewisePowerLaw(g, eta, {2, 4, "gammadot", 1.0});
  expectRecovered(f, "alpha1", 1.1, 0.02);
  expectRecovered(f, "alpha2", 1.7, 0.02);
  expectRecovered(f, "alpha3", 1.2, 0.02);
  expectRecovered(f, "break1", 2.0, 0.02);
  expectRecovered(f, "break2", 20.0, 0.02);
  expectRecovered(f, "K1", 800.0, 0.02);
  // Continuity: the segments meet at the breaks.
  const double b1 = f.value("break1");
  EXPECT_NEAR(f.value("K1") * std::pow(b1, -f.value("alpha1")), f.value("K2") * std::pow(b1, -f.value("alpha2")),
              1e-9 * f.value("K1"));
  EXPECT_NEAR(piecewisePowerLaw(f, 100.0), threeRegimes(100.0, 800.0, 1.1, 1.7, 1.2, 2.0, 20.0),
              0.03 * threeRegimes(100.0, 800.0, 1.1, 1.7, 1.2, 2.0, 20.0));
}

TEST(PiecewisePowerLaw, OneBreak) {
  std::vector<double> g, eta;
  for (int k = 0; k < 40; ++k) {
    const double x = 0.1 * std::pow(1e3, k / 39.0);
    g.push_back(x);
    eta.push_back(threeRegimes(x, 100.0, 0.9, 2.0, 2.0, 5.0, 1e9));
  }
  const FitResult f = fitPiecewisePowerLaw(g, eta, {1, 4, "gammadot", 1.0});
  EXPECT_NEAR(f.value("alpha1"), 0.9, 1e-6);
  EXPECT_NEAR(f.value("alpha2"), 2.0, 1e-6);
  EXPECT_NEAR(f.value("break1"), 5.0, 1e-4);
}

TEST(PiecewisePowerLaw, DegenerateInputIsRefused) {
  std::vector<double> g{1, 2, 3, 4, 5, 6, 7, 8}, eta{9, 8, 7, 6, 5, 4, 3, 2};
  EXPECT_THROW(fitPiecewisePowerLaw(g, eta, {2, 4, "gammadot", 1.0}), std::invalid_argument);  // too few
  std::vector<double> same(20, 3.0), etas(20, 10.0);
  for (int k = 0; k < 20; ++k) etas[k] = 10.0 + k;
  EXPECT_THROW(fitPiecewisePowerLaw(same, etas, {1, 4, "gammadot", 1.0}), std::invalid_argument);  // constant rate
  std::vector<double> g20, bad;
  for (int k = 0; k < 20; ++k) {
    g20.push_back(1.0 + k);
    bad.push_back(k == 5 ? -1.0 : 10.0 / (1.0 + k));
  }
  EXPECT_THROW(fitPiecewisePowerLaw(g20, bad, {1, 4, "gammadot", 1.0}), std::invalid_argument);
  EXPECT_THROW(fitPiecewisePowerLaw(g20, g20, {0, 4, "gammadot", 1.0}), std::invalid_argument);
}
