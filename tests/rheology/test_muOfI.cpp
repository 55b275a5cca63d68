// mu(I) with cohesion (Jop, Forterre, Pouliquen 2006): recovery and degenerate input.
#include <gtest/gtest.h>

#include <limits>

#include "recovery.hpp"
#include "rheology/fits/muOfI.hpp"
#include "syntheticData.hpp"

using namespace wetgran::rheology;
using fixtures::expectRecovered;

TEST(MuOfI, ClosedFormLimits) {
  // mu(I -> 0) = muS, mu(I0) = (muS + mu2)/2, mu(I -> inf) = mu2.
  EXPECT_NEAR(muOfI(1e-12, 0.38, 0.64, 0.28), 0.38, 1e-10);
  EXPECT_DOUBLE_EQ(muOfI(0.28, 0.38, 0.64, 0.28), 0.51);
  EXPECT_NEAR(muOfI(1e12, 0.38, 0.64, 0.28), 0.64, 1e-10);
}

TEST(MuOfI, RecoversAllFourParameters) {
  const fixtures::MuILaw law;  // muS 0.38, mu2 0.64, I0 0.28, c 5 Pa
  const CellTable t = fixtures::muICells(law, 600, 0.01, 21);
  const FitResult f = fitMuI(t.I, t.p, t.tau);
  expectRecovered(f, "muS", law.muS, 0.02);
  expectRecovered(f, "mu2", law.mu2, 0.02);
  expectRecovered(f, "I0", law.I0, 0.02);
  expectRecovered(f, "c", law.c, 0.02);
  EXPECT_GT(f.rSquared, 0.9);
  EXPECT_EQ(f.covariance.rows(), 4);
  EXPECT_EQ(f.residual, "|tau|/p [-]");
}

TEST(MuOfI, ShearStressResidualsAlsoRecover) {
  const fixtures::MuILaw law;
  const CellTable t = fixtures::muICells(law, 600, 0.01, 22);
  const FitResult f = fitMuI(t.I, t.p, t.tau, {std::nullopt, MuIResidual::kShearStress});
  expectRecovered(f, "muS", law.muS, 0.02);
  expectRecovered(f, "mu2", law.mu2, 0.02);
  expectRecovered(f, "I0", law.I0, 0.02);
  expectRecovered(f, "c", law.c, 0.02);
}

TEST(MuOfI, DryMaterialWithCohesionFixed) {
  fixtures::MuILaw law;
  law.c = 0.0;
  const CellTable t = fixtures::muICells(law, 500, 0.01, 23);
  const FitResult f = fitMuI(t.I, t.p, t.tau, {0.0});
  expectRecovered(f, "muS", law.muS, 0.02);
  expectRecovered(f, "mu2", law.mu2, 0.02);
  expectRecovered(f, "I0", law.I0, 0.02);
  EXPECT_TRUE(f.parameter("c").fixed);
  EXPECT_EQ(f.covariance(3, 3), 0.0);
}

TEST(MuOfI, DegenerateInputIsRefused) {
  const CellTable t = fixtures::muICells({}, 40, 0.01, 24);
  auto cut = [](std::vector<double> v, std::size_t n) { v.resize(n); return v; };
  EXPECT_THROW(fitMuI(cut(t.I, 5), cut(t.p, 5), cut(t.tau, 5)), std::invalid_argument);  // too few
  // All cells at one I: mu2 and I0 cannot be separated from muS.
  const std::vector<double> I(40, 0.01);
  EXPECT_THROW(fitMuI(I, t.p, t.tau), std::invalid_argument);
  auto withNan = t.tau;
  withNan[7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fitMuI(t.I, t.p, withNan), std::invalid_argument);
  auto negative = t.p;
  negative[3] = -10.0;
  try {
    fitMuI(t.I, negative, t.tau);
    ADD_FAILURE() << "negative pressure accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("point 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("p > 0"), std::string::npos) << e.what();
  }
  auto zeroI = t.I;
  zeroI[0] = 0.0;
  EXPECT_THROW(fitMuI(zeroI, t.p, t.tau), std::invalid_argument);
}
