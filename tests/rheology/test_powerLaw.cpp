// eta = K gammadot^-alpha (paper Eq. 2): recovery, the paper's Table 1, the shipped
// example in cases/rheometer, and degenerate input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <limits>

#include "recovery.hpp"
#include "rheology/fits/powerLaw.hpp"
#include "rheology/readers/rheometerCsv.hpp"
#include "rheology/readers/syntheticFlowCurve.hpp"

using namespace wetgran::rheology;
using fixtures::expectRecovered;

namespace {
// Paper Table 1: F35 + synthetic resin 1 %, F35 + sodium silicate 2 %, at 4 and 8 kPa.
const std::vector<PowerLawCurve> kTable1 = {
    {2084, 0.90, 4000}, {3291, 1.07, 8000}, {1807, 1.11, 4000}, {2603, 1.10, 8000}};

std::filesystem::path sourceDir() {
  const char* dir = std::getenv("WETGRAN_SOURCE_DIR");
  return dir ? dir : ".";
}
}  // namespace

TEST(PowerLaw, ExactCurveIsExact) {
  std::vector<double> g, eta;
  for (double x : {0.5, 1.0, 3.0, 10.0, 50.0}) {
    g.push_back(x);
    eta.push_back(powerLaw(x, 2084.0, 0.9));
  }
  const FitResult f = fitPowerLaw(g, eta);
  EXPECT_NEAR(f.value("K"), 2084.0, 1e-8);
  EXPECT_NEAR(f.value("alpha"), 0.9, 1e-12);
  EXPECT_NEAR(f.rSquared, 1.0, 1e-12);
}

TEST(PowerLaw, ReferenceRateRescalesK) {
  // K at gammaDotRef = 10 1/s is eta(10) = K_1 10^-alpha.
  std::vector<double> g{0.5, 2, 8, 40}, eta;
  for (double x : g) eta.push_back(powerLaw(x, 1807.0, 1.11));
  const FitResult f = fitPowerLaw(g, eta, {"gammadot", 10.0});
  EXPECT_NEAR(f.value("K"), 1807.0 * std::pow(10.0, -1.11), 1e-8);
  EXPECT_EQ(f.value("gammaDotRef"), 10.0);
}

TEST(PowerLaw, RecoversFromNoisyCurveWithin2Percent) {
  const RheometerData d = makePowerLawCurves({{2500.0, 1.0, 6000.0}}, {0.4, 200.0, 60, 0.02, 7});
  const FitResult f = fitPowerLaw(d.gammadot, d.eta);
  expectRecovered(f, "K", 2500.0, 0.02);
  expectRecovered(f, "alpha", 1.0, 0.02);
  EXPECT_NEAR(f.residualStandardDeviation, 0.02, 0.005);  // ln(1 + 0.02 e) ≈ 0.02 e
}

TEST(PowerLaw, Table1RecoveredWithin3PercentFrom5PercentNoise) {
  // Each curve on its own seed, 81 log-spaced rates over 0.4-200 1/s (the paper's fit
  // range). K is eta at 1 1/s, near the low end of the data, so its error carries the
  // lever arm of the line: sigma(ln K) ≈ 0.05/sqrt(n) x 1.6, which is 1 % for n = 81
  // and makes 3 % a 3-sigma criterion (with 41 points it would be 2 sigma).
  for (std::size_t k = 0; k < kTable1.size(); ++k) {
    const auto& c = kTable1[k];
    const RheometerData d = makePowerLawCurves({c}, {0.4, 200.0, 81, 0.05, 100 + static_cast<unsigned long>(k)});
    const FitResult f = fitPowerLaw(d.gammadot, d.eta);
    EXPECT_NEAR(f.value("K"), c.K, 0.03 * c.K) << "curve " << k << ", K +- " << f.parameter("K").standardError;
    EXPECT_NEAR(f.value("alpha"), c.alpha, 0.03 * c.alpha) << "curve " << k;
    EXPECT_LT(f.parameter("K").standardError, 0.015 * c.K);
  }
}

TEST(PowerLaw, ShippedRheometerExampleRecoversTable1) {
  // cases/rheometer/*.csv are made by cases/rheometer/make-curves.sh from Table 1.
  const auto dir = sourceDir() / "cases" / "rheometer";
  const std::pair<const char*, std::vector<PowerLawCurve>> files[] = {
      {"F35_resin_1pct.csv", {kTable1[0], kTable1[1]}},
      {"F35_sodium_silicate_2pct.csv", {kTable1[2], kTable1[3]}}};
  for (const auto& [name, curves] : files) {
    const RheometerData d = readRheometerCsv(dir / name);
    const auto levels = groupByPressure(d, 0.05);
    ASSERT_EQ(levels.size(), 2u) << name;
    for (std::size_t l = 0; l < 2; ++l) {
      std::vector<double> g, eta;
      for (std::size_t i : levels[l].rows) {
        g.push_back(d.gammadot[i]);
        eta.push_back(d.eta[i]);
      }
      EXPECT_NEAR(levels[l].pe, curves[l].pe, 1e-9);
      const FitResult f = fitPowerLaw(g, eta);
      EXPECT_NEAR(f.value("K"), curves[l].K, 0.03 * curves[l].K) << name << " level " << l;
      EXPECT_NEAR(f.value("alpha"), curves[l].alpha, 0.03 * curves[l].alpha) << name << " level " << l;
    }
  }
}

TEST(PowerLaw, LocalLawInInertialNumber) {
  std::vector<double> I, eta;
  for (double x = 1e-4; x < 1e-1; x *= 1.5) {
    I.push_back(x);
    eta.push_back(powerLaw(x, 0.3, 1.0));
  }
  const FitResult f = fitPowerLaw(I, eta, {"I", 1.0});
  EXPECT_EQ(f.law, "powerLawI");
  EXPECT_NEAR(f.value("alpha"), 1.0, 1e-12);
  EXPECT_NEAR(f.value("K"), 0.3, 1e-10);
}

TEST(PowerLaw, DegenerateInputIsRefused) {
  EXPECT_THROW(fitPowerLaw({1, 2}, {10, 5}), std::invalid_argument);                  // too few
  EXPECT_THROW(fitPowerLaw({2, 2, 2, 2}, {10, 9, 11, 10}), std::invalid_argument);    // constant rate
  EXPECT_THROW(fitPowerLaw({1, 2, 3, 4}, {10, 10, 10, 10}), std::invalid_argument);   // constant eta
  EXPECT_THROW(fitPowerLaw({1, 2, std::nan(""), 4}, {10, 5, 3, 2}), std::invalid_argument);
  EXPECT_THROW(fitPowerLaw({1, 2, 3, 4}, {10, -5, 3, 2}), std::invalid_argument);     // eta < 0
  EXPECT_THROW(fitPowerLaw({1, 0, 3, 4}, {10, 5, 3, 2}), std::invalid_argument);      // rate 0
  EXPECT_THROW(fitPowerLaw({1, 2, 3, 4}, {10, 5, 3, 2}, {"pressure", 1.0}), std::invalid_argument);
}
