// The calibration's pieces against known answers (rheology/calibration/): the response
// surface recovers the polynomial a design was sampled from and refuses terms the design
// cannot separate; the calibration recovers the point a synthetic measurement was made
// at, within the uncertainty it reports, names the direction a factor without effect
// leaves open, and says when no point of the design reaches the measured slope.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "rheology/calibration/calibration.hpp"
#include "rheology/calibration/designTable.hpp"
#include "rheology/calibration/responseSurface.hpp"
#include "tempFolder.hpp"

namespace wetgran::rheology {
namespace {

using fixtures::TempFolder;

// 2^(4-1), I = x1 x2 x3 x4, plus the centre (workflow/calibration/design.py)
Eigen::MatrixXd halfFraction() {
  Eigen::MatrixXd x(9, 4);
  int r = 0;
  for (int a = -1; a <= 1; a += 2)
    for (int b = -1; b <= 1; b += 2)
      for (int c = -1; c <= 1; c += 2) x.row(r++) << a, b, c, a * b * c;
  x.row(8).setZero();
  return x;
}

// 3^2 face-centred central composite (corners, axial points, centre)
Eigen::MatrixXd centralComposite2() {
  Eigen::MatrixXd x(9, 2);
  x << -1, -1, -1, 1, 1, -1, 1, 1, -1, 0, 1, 0, 0, -1, 0, 1, 0, 0;
  return x;
}

TEST(ResponseSurface, RecoversTheQuadraticItWasSampledFrom) {
  const Eigen::MatrixXd x = centralComposite2();
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double a = x(i, 0), b = x(i, 1);
    y(i) = 1.5 + 0.3 * a - 0.7 * b + 0.2 * a * b + 0.4 * a * a - 0.1 * b * b;
  }
  const ResponseSurface s = fitResponseSurface("y", x, y, SurfaceTerms::quadratic, {"a", "b"});
  ASSERT_EQ(s.termNames.size(), 6u);
  const double expected[] = {1.5, 0.3, -0.7, 0.2, 0.4, -0.1};
  for (int t = 0; t < 6; ++t) EXPECT_NEAR(s.coefficients(t), expected[t], 1e-12) << s.termNames[t];
  Eigen::VectorXd at(2);
  at << 0.3, -0.6;
  EXPECT_NEAR(s.value(at), 1.5 + 0.09 + 0.42 - 0.036 + 0.036 - 0.036, 1e-12);
  // the gradient against a central difference
  const double h = 1e-6;
  Eigen::VectorXd e0 = at, e1 = at;
  e0(0) += h;
  e1(1) += h;
  EXPECT_NEAR(s.gradient(at)(0), (s.value(e0) - s.value(at)) / h, 1e-5);
  EXPECT_NEAR(s.gradient(at)(1), (s.value(e1) - s.value(at)) / h, 1e-5);
}

TEST(ResponseSurface, HalfFractionCarriesLinearPlusCurvatureButNotTheFullQuadratic) {
  const Eigen::MatrixXd x = halfFraction();
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) y(i) = 2.0 + 0.5 * x(i, 0) - 0.25 * x(i, 3) + 0.1 * x.row(i).squaredNorm();
  const ResponseSurface s = fitResponseSurface("ln K", x, y, SurfaceTerms::linearCurvature, {"a", "b", "c", "d"});
  EXPECT_NEAR(s.coefficients(0), 2.0, 1e-12);
  EXPECT_NEAR(s.coefficients(1), 0.5, 1e-12);
  EXPECT_NEAR(s.coefficients(4), -0.25, 1e-12);
  EXPECT_NEAR(s.coefficients(5), 0.1, 1e-12);
  try {
    fitResponseSurface("ln K", x, y, SurfaceTerms::quadratic, {"a", "b", "c", "d"});
    FAIL() << "a quadratic in four factors from nine points must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("quadratic"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseSurfaceTerms("cubic"), std::invalid_argument);
}

// A synthetic campaign: ln K_p and alpha_p linear in x (with a little curvature), the
// measurement made at x_true with 5 % multiplicative noise, as cases/rheometer's curves.
struct SyntheticCampaign {
  DesignTable design;
  RheometerData measured;
};

// mu_c raises K at both levels, mu_r more at 8 kPa, vb_nl (a cohesion) more at 4 kPa
double lnKModel(const Eigen::VectorXd& x, double pe, bool thirdActs) {
  return std::log(pe / 4.0) + 0.6 * x(0) + 0.3 * x(1) * (pe / 8000.0) - 0.2 * (pe / 8000.0) +
         (thirdActs ? 0.25 * x(2) * (8000.0 / pe - 1.2) : 0.0);
}
double alphaModel(const Eigen::VectorXd& x, double pe) { return 0.93 + 0.02 * x(0) - 0.03 * x(1) * pe / 8000.0; }

SyntheticCampaign synthetic(const Eigen::VectorXd& truth, bool thirdActs, double alphaShift = 0.0) {
  SyntheticCampaign s;
  s.design.file = "synthetic-design.csv";
  s.design.factors = {{"mu_c", 0.1, 0.5}, {"mu_r", 0.0, 0.2}, {"vb_nl", 20.0, 80.0}};
  // the full 2^3 and the centre; the responses with the scatter of DEM runs (3 % in K,
  // 0.005 in alpha), which the surfaces' residuals and so the reported uncertainty carry
  Eigen::MatrixXd pts(9, 3);
  pts << -1, -1, -1, -1, -1, 1, -1, 1, -1, -1, 1, 1, 1, -1, -1, 1, -1, 1, 1, 1, -1, 1, 1, 1, 0, 0, 0;
  std::mt19937 designRng(11);
  std::normal_distribution<double> designNoise(0.0, 1.0);
  for (double pe : {4000.0, 8000.0})
    for (Eigen::Index i = 0; i < pts.rows(); ++i) {
      DesignRow row;
      row.name = "p" + std::to_string(i);
      row.pe = pe;
      row.x = pts.row(i).transpose();
      row.K = std::exp(lnKModel(row.x, pe, thirdActs) + 0.03 * designNoise(designRng));
      row.alpha = alphaModel(row.x, pe) + 0.005 * designNoise(designRng);
      s.design.rows.push_back(row);
    }
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  s.measured.file = "synthetic-rheometer.csv";
  for (double pe : {4000.0, 8000.0})
    for (int q = 0; q < 41; ++q) {
      const double gd = 0.4 * std::pow(500.0, q / 40.0);
      const double eta = std::exp(lnKModel(truth, pe, thirdActs)) * std::pow(gd, -(alphaModel(truth, pe) + alphaShift)) *
                         (1.0 + 0.05 * normal(rng));
      s.measured.gammadot.push_back(gd);
      s.measured.eta.push_back(eta);
      s.measured.tau.push_back(eta * gd);
      s.measured.pe.push_back(pe);
      s.measured.line.push_back(static_cast<std::size_t>(q));
    }
  return s;
}

TEST(Calibration, RecoversThePointTheMeasurementWasMadeAtWithinItsUncertainty) {
  Eigen::VectorXd truth(3);
  truth << 0.35, -0.4, 0.2;
  const SyntheticCampaign s = synthetic(truth, true);
  CalibrationOptions o;
  o.terms = SurfaceTerms::linear;
  const CalibrationResult c = calibrate(s.design, s.measured, o);
  ASSERT_EQ(c.levels.size(), 2u);
  EXPECT_EQ(c.measuredPoints, 82u);
  EXPECT_GT(c.levels[0].lnK.residualStandardDeviation, 0.01);  // the design's scatter is seen
  for (Eigen::Index j = 0; j < 3; ++j) {
    const double sd = std::sqrt(c.covarianceCoded(j, j));
    EXPECT_NEAR(c.best.x(j), truth(j), 2.0 * sd) << "factor " << j << " +- " << sd;
    EXPECT_LT(sd, 0.5) << "factor " << j << " is barely determined";
  }
  for (bool edge : c.atEdge) EXPECT_FALSE(edge);
  EXPECT_TRUE(c.limits.empty()) << c.limits.front();
  // the physical values follow the box: mu_c = 0.3 + 0.2 x
  EXPECT_NEAR(c.best.physical(0), 0.3 + 0.2 * c.best.x(0), 1e-12);
  // the surrogate's best is no worse than the design's best point
  EXPECT_LE(c.best.objective, c.closestDesignPoint.objective + 1e-9);
}

TEST(Calibration, NamesTheDirectionAFactorWithoutEffectLeavesOpen) {
  Eigen::VectorXd truth(3);
  truth << 0.2, 0.3, 0.0;
  const SyntheticCampaign s = synthetic(truth, false);  // vb_nl changes nothing
  CalibrationOptions o;
  o.terms = SurfaceTerms::linear;
  const CalibrationResult c = calibrate(s.design, s.measured, o);
  ASSERT_FALSE(c.directions.empty());
  const UncertainDirection& open = c.directions.front();  // the largest standard deviation
  EXPECT_FALSE(open.separated) << open.standardDeviation;
  EXPECT_GT(std::abs(open.coded(2)), 0.99) << "the open direction is vb_nl's";
  EXPECT_TRUE(c.directions.back().separated);
}

TEST(Calibration, SaysWhenNoDesignPointReachesTheMeasuredSlope) {
  Eigen::VectorXd truth(3);
  truth << 0.0, 0.0, 0.0;
  const SyntheticCampaign s = synthetic(truth, true, 0.2);  // alpha ~ 1.13 measured
  const CalibrationResult c = calibrate(s.design, s.measured, CalibrationOptions{SurfaceTerms::linear});
  bool named = false;
  for (const auto& l : c.limits) named = named || l.find("alpha > 1") != std::string::npos;
  EXPECT_TRUE(named);
  EXPECT_FALSE(c.closestDesignName.empty());
}

TEST(Calibration, RefusesAMeasuredLevelTheDesignDidNotRun) {
  Eigen::VectorXd truth = Eigen::VectorXd::Zero(3);
  SyntheticCampaign s = synthetic(truth, true);
  for (double& pe : s.measured.pe)
    if (pe > 5000.0) pe = 12000.0;
  try {
    calibrate(s.design, s.measured, CalibrationOptions{SurfaceTerms::linear});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("12 kPa"), std::string::npos) << e.what();
  }
}

TEST(DesignTable, ReadsFactorsAndRowsAndNamesWhatIsWrong) {
  TempFolder tmp;
  const std::string head = "# factor.mu_c = 0.1, 0.5\n# factor.vb_nl = 20, 80\n"
                           "name,p_e[Pa],x_mu_c,x_vb_nl,K[Pa s],K_se[Pa s],alpha,alpha_se\n";
  const auto good = tmp.write("good.csv", head + "a,4000,-1,1,250.5,3,0.9,0.01\nb,8000,0,0,400,4,0.88,0.01\n");
  const DesignTable t = readDesignTable(good);
  ASSERT_EQ(t.factors.size(), 2u);
  EXPECT_EQ(t.factors[1].name, "vb_nl");
  EXPECT_DOUBLE_EQ(t.factors[1].physical(1.0), 80.0);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rows[0].K, 250.5);
  EXPECT_DOUBLE_EQ(t.rows[1].x(0), 0.0);
  const auto outside = tmp.write("outside.csv", head + "a,4000,-1.5,1,250,3,0.9,0.01\n");
  const std::string e1 = fixtures::errorOf([&] { readDesignTable(outside); });
  EXPECT_NE(e1.find("outside.csv:4"), std::string::npos) << e1;
  EXPECT_NE(e1.find("x_mu_c"), std::string::npos) << e1;
  const auto noBox = tmp.write("nobox.csv", "name,p_e[Pa],x_mu_c,K[Pa s],K_se[Pa s],alpha,alpha_se\na,4000,0,1,0,1,0\n");
  EXPECT_NE(fixtures::errorOf([&] { readDesignTable(noBox); }).find("# factor.mu_c"), std::string::npos);
  const auto badK = tmp.write("badk.csv", head + "a,4000,0,0,-2,3,0.9,0.01\n");
  EXPECT_NE(fixtures::errorOf([&] { readDesignTable(badK); }).find("K must be"), std::string::npos);
}

// A factor on a log scale (design.py, scale: log): coded 0 is the geometric mean, the
// slope that carries a coded standard error into physical units is value x ln(high/low)/2
// (the derivative of the map, checked by a central difference); a bad scale is named.
TEST(DesignTable, ReadsALogScaleFactorAndItsSlope) {
  TempFolder tmp;
  const auto good = tmp.write("log.csv",
                              "# factor.mu_c = 0.01, 0.16, log\n# factor.vb_nl = 20, 80, linear\n"
                              "name,p_e[Pa],x_mu_c,x_vb_nl,K[Pa s],K_se[Pa s],alpha,alpha_se\n"
                              "a,4000,-1,1,250.5,3,0.9,0.01\n");
  const DesignTable t = readDesignTable(good);
  ASSERT_EQ(t.factors.size(), 2u);
  const DesignFactor& mu = t.factors[0];
  EXPECT_TRUE(mu.logScale);
  EXPECT_FALSE(t.factors[1].logScale);
  EXPECT_NEAR(mu.physical(-1.0), 0.01, 1e-15);
  EXPECT_NEAR(mu.physical(1.0), 0.16, 1e-15);
  EXPECT_NEAR(mu.physical(0.0), 0.04, 1e-15);   // sqrt(0.01 x 0.16)
  EXPECT_NEAR(mu.physical(0.5), 0.08, 1e-15);   // a quarter of the way in ln: 0.01 x 16^0.75
  const double h = 1e-6;
  EXPECT_NEAR(mu.slope(0.3), (mu.physical(0.3 + h) - mu.physical(0.3 - h)) / (2 * h), 1e-8);
  EXPECT_DOUBLE_EQ(t.factors[1].slope(0.3), 30.0);
  const std::string tail = "name,p_e[Pa],x_mu_c,K[Pa s],K_se[Pa s],alpha,alpha_se\na,4000,0,1,0,1,0\n";
  const auto badScale = tmp.write("badscale.csv", "# factor.mu_c = 0.01, 0.16, cubic\n" + tail);
  EXPECT_NE(fixtures::errorOf([&] { readDesignTable(badScale); }).find("'linear' or 'log'"), std::string::npos);
  const auto zeroLow = tmp.write("zerolow.csv", "# factor.mu_c = 0, 0.16, log\n" + tail);
  EXPECT_NE(fixtures::errorOf([&] { readDesignTable(zeroLow); }).find("LOW > 0"), std::string::npos);
}

}  // namespace
}  // namespace wetgran::rheology
