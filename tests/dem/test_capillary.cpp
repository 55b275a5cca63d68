// The capillary bridge (Eq. 11-12) through the engine: the paper's validation case
// (Fig. 7), rupture at s_crit, no force after rupture, re-forming only at a new
// contact, and the full Willett closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/interaction/ruptureDistance.hpp"
#include "dem/interaction/willettFull.hpp"
#include "dem/interaction/willettSimple.hpp"
#include "dem/experiments/capillaryBridge/capillaryBridgeValidation.hpp"
#include "dem/engine/demEngine.hpp"
#include "tests/dem/test_two_spheres.hpp"

using namespace wetgran::dem;
using wetgran::dem::testing::mover;
using wetgran::dem::testing::twoSphereSettings;
using wetgran::dem::testing::twoSpheres;

TEST(Capillary, RuptureDistanceClosedForm) {
  // Eq. 12 by hand for V = 13.6 nl, R = 2.4 mm, theta = 0 and 20 deg.
  const double r = 2.4e-3, v = 13.6e-12, vs = v / (r * r * r);
  const double expected = r * (std::pow(vs, 1.0 / 3.0) + 0.1 * std::pow(vs, 2.0 / 3.0));
  EXPECT_NEAR(ruptureDistance(r, v, 0.0), expected, 1e-12 * expected);
  const double theta = 20.0 * M_PI / 180.0;
  EXPECT_NEAR(ruptureDistance(r, v, theta), (1.0 + 0.5 * theta) * expected, 1e-12 * expected);
}

TEST(Capillary, PaperValidationMatchesEq11AndRupturesAtEq12) {
  CapillaryValidationSetup setup;  // the paper's case
  setup.rowInterval = 1;
  const auto rows = runCapillaryValidation(setup);
  ASSERT_FALSE(rows.empty());
  for (double volume : setup.bridgeVolumes) {
    const double sCrit = ruptureDistance(setup.radius, volume, 0.0);
    const double travel = setup.separationSpeed * setup.timeStep;
    bool ruptured = false;
    int intactRows = 0, brokenRows = 0;
    double lastIntactGap = -1.0;
    for (const auto& row : rows) {
      if (row.bridgeVolume != volume) continue;
      if (row.bridgeIntact) {
        ASSERT_FALSE(ruptured) << "the bridge re-formed without a contact at s = " << row.gap;
        const double expected =
            willettSimple(row.gap, setup.radius, setup.surfaceTension, 1.0, volume);
        EXPECT_NEAR(row.force, expected, 1e-6 * expected) << "s = " << row.gap;
        EXPECT_LE(row.gap, sCrit);
        lastIntactGap = row.gap;
        ++intactRows;
      } else {
        if (!ruptured) {
          EXPECT_GT(row.gap, sCrit);
          EXPECT_LE(row.gap - sCrit, travel * (1.0 + 1e-6)) << "rupture late";
        }
        ruptured = true;
        EXPECT_EQ(row.force, 0.0) << "force after rupture at s = " << row.gap;
        ++brokenRows;
      }
    }
    EXPECT_TRUE(ruptured);
    EXPECT_GT(intactRows, 1000);
    EXPECT_GT(brokenRows, 10);
    EXPECT_GE(lastIntactGap, sCrit - travel * (1.0 + 1e-6));
  }
}

TEST(Capillary, BridgeReformsOnlyAtNewContact) {
  const double r = 1e-3, volume = 42e-12;
  const DemEngineSettings s = twoSphereSettings(CapillaryLaw::willettSimple, volume);
  DemEngine sys(s, twoSpheres(r, 2.0 * r + 1e-9, -1e-3));  // just apart, approaching
  auto moverIndex = [&]() { return mover(sys); };
  auto gap = [&]() { return wetgran::dem::testing::gap(sys, r); };
  EXPECT_EQ(sys.bridgeCount(), 0u) << "no bridge before the first contact";
  EXPECT_EQ(sys.particles().force[moverIndex()].norm(), 0.0);
  sys.run(5);  // into contact
  ASSERT_LT(gap(), 0.0);
  EXPECT_EQ(sys.bridgeCount(), 1u);
  // Pull apart beyond rupture.
  const double sCrit = ruptureDistance(r, volume, 0.0);
  sys.mutableParticles().velocity[moverIndex()] = Vec3(1e-2, 0.0, 0.0);
  while (gap() <= sCrit) sys.step();
  sys.step();
  EXPECT_EQ(sys.bridgeCount(), 0u);
  // Approach to half the rupture distance: still no bridge (hysteresis).
  sys.mutableParticles().velocity[moverIndex()] = Vec3(-1e-2, 0.0, 0.0);
  while (gap() > 0.5 * sCrit) sys.step();
  EXPECT_EQ(sys.bridgeCount(), 0u);
  EXPECT_EQ(sys.particles().force[moverIndex()].norm(), 0.0);
  // New contact: the bridge forms again, and acts after separation.
  while (gap() > -1e-7) sys.step();
  EXPECT_EQ(sys.bridgeCount(), 1u);
  sys.mutableParticles().velocity[moverIndex()] = Vec3(1e-2, 0.0, 0.0);
  while (gap() < 0.5 * sCrit) sys.step();
  EXPECT_EQ(sys.bridgeCount(), 1u);
  const double expected = willettSimple(gap(), r, s.capillary.surfaceTension, 1.0, volume);
  EXPECT_NEAR(-sys.particles().force[moverIndex()].x(), expected, 1e-9 * expected);
}

TEST(Capillary, WillettFullClosedForm) {
  // At contact the full form is exp(f1) in units of 2 pi R gamma: slightly below the
  // simple form's 1, the more the larger the bridge (0.89 for 74.2 nl on R = 2.4 mm),
  // since it keeps the finite-volume correction that Eq. 11 drops; it decreases
  // monotonically with the gap.
  const double r = 2.4e-3, gamma = 20.6e-3;
  for (double v : {13.6e-12, 31.3e-12, 74.2e-12}) {
    const auto c = willettFullCoefficients(v, r, 0.0);
    const double f0 = willettFull(0.0, r, gamma, v, c);
    EXPECT_NEAR(f0, 2.0 * M_PI * r * gamma * std::exp(c.f1), 1e-15);
    EXPECT_NEAR(f0 / willettSimple(0.0, r, gamma, 1.0, v), 1.0, 0.15);
    EXPECT_LT(f0, willettSimple(0.0, r, gamma, 1.0, v));
    double prev = f0;
    const double sCrit = ruptureDistance(r, v, 0.0);
    for (int k = 1; k <= 50; ++k) {
      const double f = willettFull(sCrit * k / 50.0, r, gamma, v, c);
      EXPECT_LT(f, prev);
      EXPECT_GT(f, 0.0);
      prev = f;
    }
    // Mid-range agreement with the simple form within 25 %.
    const double sMid = 0.3 * sCrit;
    EXPECT_NEAR(willettFull(sMid, r, gamma, v, c) / willettSimple(sMid, r, gamma, 1.0, v), 1.0, 0.25);
  }
}
