// The flow-rule table (rheology/fits/flowRules): every law a fit produces has exactly
// one row, so the report and the range checks find it; a fit of no known law gets none.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "rheology/fits/flowRules.hpp"
#include "rheology/fits/frictionLaw.hpp"
#include "rheology/fits/muOfI.hpp"
#include "rheology/fits/piecewisePowerLaw.hpp"
#include "rheology/fits/powerLaw.hpp"

using namespace wetgran::rheology;

TEST(FlowRules, OneRowPerLawWithADescription) {
  std::set<std::string> laws;
  for (const FlowRule& rule : flowRules()) {
    EXPECT_TRUE(laws.insert(rule.law).second) << "two rows for " << rule.law;
    EXPECT_NE(std::string(rule.description), "") << rule.law;
  }
  EXPECT_EQ(laws, (std::set<std::string>{"muI", "friction", "powerLaw", "powerLawI", "piecewisePowerLaw"}));
}

TEST(FlowRules, EveryFitFindsItsRow) {
  std::vector<double> x, eta, p, tau, I;
  for (int k = 0; k < 40; ++k) {
    x.push_back(0.5 * std::pow(1.2, k));
    eta.push_back(powerLaw(x.back(), 2000.0, 0.9) * (1.0 + 0.01 * ((k * 7) % 5 - 2)));
    p.push_back(100.0 + 25.0 * k);
    I.push_back(1e-3 * std::pow(1.15, k));
    tau.push_back((muOfI(I.back(), 0.38, 0.64, 0.28) + 0.002 * ((k * 3) % 5 - 2)) * p.back() + 5.0);
  }
  const std::vector<FitResult> fits{fitMuI(I, p, tau), fitFrictionLaw(p, tau), fitPowerLaw(x, eta, {"gammadot", 1.0}),
                                    fitPowerLaw(I, eta, {"I", 1.0}), fitPiecewisePowerLaw(x, eta, {1, 4, "gammadot", 1.0})};
  for (const FitResult& f : fits) {
    const FlowRule* rule = findFlowRule(f);
    ASSERT_NE(rule, nullptr) << f.law;
    EXPECT_EQ(rule->law, f.law);
  }
  // The hooks are the laws' own expressions.
  EXPECT_EQ(findFlowRule(fits[1])->shearStress(fits[1], 300.0),
            frictionLaw(300.0, fits[1].value("muM"), fits[1].value("c")));
  EXPECT_EQ(findFlowRule(fits[2])->viscosity(fits[2], 3.0),
            powerLaw(3.0, fits[2].value("K"), fits[2].value("alpha"), fits[2].value("gammaDotRef")));
  EXPECT_EQ(findFlowRule(FitResult{}), nullptr);
}
