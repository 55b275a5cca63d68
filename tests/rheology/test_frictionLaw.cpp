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
  const FitResult f = fitFrictionLaw(l.p, l.tau, FrictionFitOptions{0.0, {}, {}, {}});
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
  EXPECT_THROW(fitFrictionLaw({300, 300, 300}, {40, 41, 42}, FrictionFitOptions{0.0, {}, {}, {}}), std::invalid_argument);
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

// Weighted fit (issue 10 item 5): points with known errors of |tau| from 1 to 10 Pa.
// The standard errors are those of (A^T W A)^-1 (times the Birge ratio if > 1), and they
// are the scatter of the fitted parameters over many data sets.
namespace {
struct WeightedLine {
  std::vector<double> p, tau, tauError, pError;
};
WeightedLine weightedLine(std::size_t n, double pNoise, unsigned seed) {
  fixtures::Noise rng(seed);
  fixtures::Noise fixed(99);  // the same abscissae and errors in every data set
  WeightedLine l;
  for (std::size_t i = 0; i < n; ++i) {
    const double p = 300.0 + 500.0 * fixed.uniform(), e = 1.0 + 9.0 * fixed.uniform();
    l.p.push_back(p + pNoise * rng.normal());
    l.tau.push_back(frictionLaw(p, 0.14, 5.0) + e * rng.normal());
    l.tauError.push_back(e);
    l.pError.push_back(pNoise);
  }
  return l;
}
double spreadOf(const std::vector<double>& v) {
  double m = 0.0, s = 0.0;
  for (double x : v) m += x / double(v.size());
  for (double x : v) s += (x - m) * (x - m) / double(v.size() - 1);
  return std::sqrt(s);
}
}  // namespace

TEST(FrictionLaw, WeightedFitHasTheStandardErrorsOfItsKnownErrors) {
  const std::size_t n = 200;
  // (A^T W A)^-1 of the abscissae and errors every data set shares.
  const WeightedLine first = weightedLine(n, 0.0, 1);
  double s00 = 0, s01 = 0, s11 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = 1.0 / (first.tauError[i] * first.tauError[i]);
    s00 += w * first.p[i] * first.p[i];
    s01 += w * first.p[i];
    s11 += w;
  }
  const double det = s00 * s11 - s01 * s01;
  const double seMu = std::sqrt(s11 / det), seC = std::sqrt(s00 / det);
  std::vector<double> mu, c, unweightedMu;
  for (unsigned seed = 1; seed <= 300; ++seed) {
    const WeightedLine l = weightedLine(n, 0.0, seed);
    const FitResult f = fitFrictionLaw(l.p, l.tau, FrictionFitOptions{std::nullopt, l.tauError, {}, {}});
    ASSERT_TRUE(f.weighting.weighted);
    // Reported: the closed form, widened by sqrt(chi^2/dof) only where that is > 1.
    EXPECT_NEAR(f.parameter("muM").standardError / seMu, 1.0, 0.15) << seed;
    EXPECT_NEAR(f.parameter("c").standardError / seC, 1.0, 0.15) << seed;
    EXPECT_GE(f.parameter("muM").standardError, seMu * (1.0 - 1e-9));
    mu.push_back(f.value("muM"));
    c.push_back(f.value("c"));
    unweightedMu.push_back(fitFrictionLaw(l.p, l.tau).value("muM"));
  }
  EXPECT_NEAR(spreadOf(mu) / seMu, 1.0, 0.1);
  EXPECT_NEAR(spreadOf(c) / seC, 1.0, 0.1);
  EXPECT_LT(spreadOf(mu), spreadOf(unweightedMu));  // weighting helps
  double meanMu = 0.0;
  for (double v : mu) meanMu += v / double(mu.size());
  EXPECT_NEAR(meanMu, 0.14, 3.0 * seMu / std::sqrt(double(mu.size())));
}

TEST(FrictionLaw, ErrorsOfPressureEnterAsEffectiveVariance) {
  // p measured with 20 Pa errors: sigma_i^2 = sigma_tau^2 + mu_m^2 sigma_p^2, and the
  // reported error of mu_m is still the scatter.
  std::vector<double> mu, reported;
  for (unsigned seed = 1; seed <= 300; ++seed) {
    const WeightedLine l = weightedLine(200, 20.0, seed);
    const FitResult f = fitFrictionLaw(l.p, l.tau, FrictionFitOptions{std::nullopt, l.tauError, l.pError, {}});
    mu.push_back(f.value("muM"));
    reported.push_back(f.parameter("muM").standardError);
  }
  double meanReported = 0.0;
  for (double v : reported) meanReported += v / double(reported.size());
  EXPECT_NEAR(meanReported / spreadOf(mu), 1.0, 0.15);
}

TEST(FrictionLaw, WithoutErrorsTheFitIsUnweightedAndSaysSo) {
  const Line l = wetLine(0.14, 5.0, 100, 3.0, 13);
  const FitResult plain = fitFrictionLaw(l.p, l.tau);
  EXPECT_FALSE(plain.weighting.weighted);
  EXPECT_NE(plain.weighting.note.find("no time-series errors"), std::string::npos) << plain.weighting.note;
  FrictionFitOptions o;
  o.tauError.assign(100, 3.0);
  o.tauError[7] = std::numeric_limits<double>::quiet_NaN();  // one cell without an error
  o.effectiveSamples.assign(100, 12.0);
  const FitResult partial = fitFrictionLaw(l.p, l.tau, o);
  EXPECT_FALSE(partial.weighting.weighted);
  EXPECT_NE(partial.weighting.note.find("1 of the 100 points"), std::string::npos) << partial.weighting.note;
  EXPECT_EQ(partial.value("muM"), plain.value("muM"));
  EXPECT_EQ(partial.weighting.effectiveSampleCells, 100u);
  EXPECT_EQ(partial.weighting.medianEffectiveSamples, 12.0);
  EXPECT_EQ(partial.weighting.totalEffectiveSamples, 1200.0);
}
