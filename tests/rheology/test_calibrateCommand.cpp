// wetgran-fit calibrate end to end: a design table whose K and alpha follow known
// response surfaces and a synthetic rheometer CSV made (wetgran-fit synthesize) at a
// known point give calibration.json with that point, its standard errors and the
// prediction; --confirm compares a confirmation row with it; a confirmation row not at
// the proposed point and a broken design table are refused with the file named.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fitCommand.hpp"
#include "tempFolder.hpp"

using namespace wetgran::rheology::fixtures;

namespace {

// ln K = ln(K0_p) + 0.5 x1 + b_p x2, alpha = 0.9 + 0.03 x1: x1 moves both levels, x2 the
// 4 kPa level more than the 8 kPa one (a cohesion), so the two levels separate x1 and x2.
double lnK(double pe, double x1, double x2) {
  return std::log(pe == 4000.0 ? 1200.0 : 2000.0) + 0.5 * x1 + (pe == 4000.0 ? 0.3 : 0.1) * x2;
}
double alpha(double x1) { return 0.9 + 0.03 * x1; }

std::string designTable() {
  std::ostringstream t;
  t << "# factor.mu_c = 0.1, 0.5\n# factor.vb_nl = 20, 80\n"
       "name,p_e[Pa],x_mu_c,x_vb_nl,K[Pa s],K_se[Pa s],alpha,alpha_se\n";
  const double pts[][2] = {{-1, -1}, {-1, 1}, {1, -1}, {1, 1}, {0, 0}, {0.5, -0.5}};
  int n = 0;
  // a small, fixed scatter (a DEM's) so that the surfaces have a residual
  const double wobble[] = {0.01, -0.012, 0.008, -0.006, 0.011, -0.009, 0.004, -0.01, 0.007, -0.005, 0.006, -0.008};
  for (const auto& p : pts)
    for (double pe : {4000.0, 8000.0}) {
      t << "p" << n / 2 << "," << pe << "," << p[0] << "," << p[1] << ","
        << std::exp(lnK(pe, p[0], p[1]) + wobble[n]) << ",5," << alpha(p[0]) + 0.5 * wobble[n] << ",0.005\n";
      ++n;
    }
  return t.str();
}

}  // namespace

TEST(CalibrateCommand, FindsThePointTheCurvesWereMadeAt) {
  TempFolder dir;
  const auto design = dir.write("design.csv", designTable());
  const double x1 = 0.4, x2 = -0.3;
  std::ostringstream curves;
  for (double pe : {4000.0, 8000.0})
    curves << " --curve " << std::exp(lnK(pe, x1, x2)) << "," << alpha(x1) << "," << pe;
  const auto measured = dir.path() / "measured.csv";
  ASSERT_EQ(wetgranFit("synthesize" + curves.str() + " --points 41 --noise 0.05 --seed 3 -o " + measured.string(),
                       dir.path() / "synth.log").status, 0);
  const CommandRun run = wetgranFit("calibrate " + design.string() + " --rheometer " + measured.string() +
                                        " --terms linear -o " + (dir.path() / "out").string(),
                                    dir.path() / "calibrate.log");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("mu_c = "), std::string::npos) << run.output;
  const auto j = nlohmann::json::parse(slurp(dir.path() / "out" / "calibration.json"));
  const double mu = j["parameters"]["mu_c"], vb = j["parameters"]["vb_nl"];
  const double sMu = j["best"]["standardErrors"]["mu_c"], sVb = j["best"]["standardErrors"]["vb_nl"];
  EXPECT_NEAR(mu, 0.3 + 0.2 * x1, 2.0 * sMu);
  EXPECT_NEAR(vb, 50.0 + 30.0 * x2, 2.0 * sVb);
  EXPECT_LT(sMu, 0.05);
  EXPECT_LT(sVb, 15.0);
  EXPECT_EQ(j["levels"].size(), 2u);
  EXPECT_FALSE(j.contains("confirmation"));

  // a confirmation row at the proposed point, with the surfaces' K and alpha there
  std::ostringstream confirm;
  confirm << "# factor.mu_c = 0.1, 0.5\n# factor.vb_nl = 20, 80\n"
             "name,p_e[Pa],x_mu_c,x_vb_nl,K[Pa s],K_se[Pa s],alpha,alpha_se\n";
  const double c1 = j["best"]["coded"]["mu_c"], c2 = j["best"]["coded"]["vb_nl"];
  for (int q = 0; q < 2; ++q) {
    const auto& level = j["best"]["levels"][q];
    confirm << std::setprecision(17) << "confirm," << level["pe"].get<double>() << "," << c1 << "," << c2 << ","
            << level["K"].get<double>() << ",5," << level["alpha"].get<double>() << ",0.005\n";
  }
  const auto confirmFile = dir.write("confirm.csv", confirm.str());
  const CommandRun confirmed = wetgranFit("calibrate " + design.string() + " --rheometer " + measured.string() +
                                              " --terms linear --confirm " + confirmFile.string() + " -o " +
                                              (dir.path() / "final").string(),
                                          dir.path() / "final.log");
  ASSERT_EQ(confirmed.status, 0) << confirmed.output;
  const auto f = nlohmann::json::parse(slurp(dir.path() / "final" / "calibration.json"));
  ASSERT_TRUE(f.contains("confirmation"));
  EXPECT_NEAR(f["confirmation"]["levels"][0]["lnKDeviationSigma"].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(f["confirmation"]["objective"].get<double>(), f["best"]["objective"].get<double>(), 1e-6);

  // a confirmation made elsewhere is refused
  const auto elsewhere = dir.write("elsewhere.csv", "# factor.mu_c = 0.1, 0.5\n# factor.vb_nl = 20, 80\n"
                                                    "name,p_e[Pa],x_mu_c,x_vb_nl,K[Pa s],K_se[Pa s],alpha,alpha_se\n"
                                                    "confirm,4000,0.9,0.9,1000,5,0.9,0.005\n"
                                                    "confirm,8000,0.9,0.9,2000,5,0.9,0.005\n");
  const CommandRun refused = wetgranFit("calibrate " + design.string() + " --rheometer " + measured.string() +
                                            " --terms linear --confirm " + elsewhere.string(),
                                        dir.path() / "refused.log");
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.output.find("elsewhere.csv"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("not at the proposed point"), std::string::npos) << refused.output;
}

TEST(CalibrateCommand, RefusesABrokenDesignTableNamingIt) {
  TempFolder dir;
  const auto broken = dir.write("broken.csv", "name,p_e[Pa],x_mu_c,K[Pa s],K_se[Pa s],alpha,alpha_se\na,4000,0,1,0,1,0\n");
  const auto measured = dir.path() / "m.csv";
  ASSERT_EQ(wetgranFit("synthesize --curve 1000,0.9,4000 -o " + measured.string(), dir.path() / "s.log").status, 0);
  const CommandRun run = wetgranFit("calibrate " + broken.string() + " --rheometer " + measured.string(),
                                    dir.path() / "run.log");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find("broken.csv"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("# factor.mu_c"), std::string::npos) << run.output;
  const CommandRun terms = wetgranFit("calibrate " + broken.string() + " --rheometer " + measured.string() +
                                          " --terms cubic",
                                      dir.path() / "terms.log");
  EXPECT_EQ(terms.status, 1);
}
