// The bridge during an overlap (material.capillary.bridge_during_overlap,
// bridgeForceActs in ruptureDistance.hpp), through the engine: two spheres at rest in
// overlap feel the spring of Eq. 8 and, with the key on (the paper's text), the bridge
// at its contact value (Eq. 11 at s = 0); with it off (the authors' LIGGGHTS) the
// spring alone. Past the contact both give f_c(s). For the vectorised law
// (willett_simple) and the scalar one (willett_full), in the forces and in the contact
// records of coarse graining.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "dem/engine/demEngine.hpp"
#include "dem/interaction/ruptureDistance.hpp"
#include "dem/interaction/willettFull.hpp"
#include "dem/interaction/willettSimple.hpp"
#include "tests/dem/test_two_spheres.hpp"

namespace wetgran::dem {

// The law's name in the test's name and messages.
void PrintTo(CapillaryLaw law, std::ostream* out) { *out << capillaryLawRow(law).name; }

namespace {

constexpr double kRadius = 1e-3, kVolume = 42e-12, kOverlap = 2e-6;

// The two spheres of test_two_spheres.hpp at rest, overlapping by kOverlap.
DemEngine restingPair(CapillaryLaw law, bool duringOverlap) {
  DemEngineSettings s = testing::twoSphereSettings(law, kVolume);
  s.capillary.duringOverlap = duringOverlap;
  return DemEngine(s, testing::twoSpheres(kRadius, 2.0 * kRadius - kOverlap, 0.0));
}

std::size_t mover(const DemEngine& e) { return testing::mover(e); }
double gap(const DemEngine& e) { return testing::gap(e, kRadius); }

// Eq. 11 or the full form for equal spheres of radius R, theta = 0.
double bridgeForce(CapillaryLaw law, double s) {
  const double gamma = LiquidBridgeParameters{}.surfaceTension;
  return law == CapillaryLaw::willettSimple ? willettSimple(s, kRadius, gamma, 1.0, kVolume)
                                            : willettFull(s, kRadius, gamma, kVolume, 0.0);
}

class BridgeDuringOverlap : public ::testing::TestWithParam<CapillaryLaw> {};

TEST_P(BridgeDuringOverlap, InOverlapTheBridgeAtContactPlusTheSpringOrTheSpringAlone) {
  const CapillaryLaw law = GetParam();
  const double spring = ContactParameters{}.normal.stiffness * kOverlap;  // Eq. 8 at rest
  const double contact = bridgeForce(law, 0.0);                           // Eq. 11 at s = 0
  ASSERT_GT(contact, 0.1 * spring) << "the bridge must matter against the spring";
  for (const bool during : {true, false}) {
    const DemEngine e = restingPair(law, during);
    const double expected = during ? spring - contact : spring;  // along +x, on the mover
    const double force = e.particles().force[mover(e)].x();
    EXPECT_NEAR(force, expected, 1e-9 * spring) << "bridge_during_overlap = " << during;
    EXPECT_EQ(e.bridgeCount(), 1u) << "the bridge exists in the overlap either way";
    const auto records = e.contacts();
    ASSERT_EQ(records.size(), 1u);
    EXPECT_NEAR(records[0].capillaryForce.norm(), during ? contact : 0.0, 1e-9 * contact);
    EXPECT_NEAR(std::abs(records[0].force.x()), std::abs(expected), 1e-9 * spring);
  }
}

TEST_P(BridgeDuringOverlap, PastTheContactBothGiveTheBridgeOfTheGap) {
  const CapillaryLaw law = GetParam();
  DemEngine on = restingPair(law, true), off = restingPair(law, false);
  const double sCrit = ruptureDistance(kRadius, kVolume, 0.0);
  for (DemEngine* e : {&on, &off}) {
    e->mutableParticles().velocity[mover(*e)] = Vec3(1e-2, 0.0, 0.0);
    while (gap(*e) < 0.3 * sCrit) e->step();
  }
  ASSERT_EQ(gap(on), gap(off));
  ASSERT_EQ(on.bridgeCount(), 1u);
  ASSERT_EQ(off.bridgeCount(), 1u);
  const double fOn = -on.particles().force[mover(on)].x();
  EXPECT_EQ(fOn, -off.particles().force[mover(off)].x());
  const double expected = bridgeForce(law, gap(on));
  EXPECT_NEAR(fOn, expected, 1e-9 * expected);
  EXPECT_EQ(on.contacts()[0].capillaryForce, off.contacts()[0].capillaryForce);
}

INSTANTIATE_TEST_SUITE_P(Laws, BridgeDuringOverlap,
                         ::testing::Values(CapillaryLaw::willettSimple, CapillaryLaw::willettFull),
                         [](const auto& info) { return std::string(capillaryLawRow(info.param).name); });

TEST(BridgeForceActs, ASelectOnTheOverlap) {
  EXPECT_EQ(bridgeForceActs(1e-9, true), 1.0);
  EXPECT_EQ(bridgeForceActs(1e-9, false), 0.0);
  EXPECT_EQ(bridgeForceActs(0.0, false), 1.0);  // touching, not overlapping: r = R_i + R_j
  EXPECT_EQ(bridgeForceActs(-1e-9, false), 1.0);
  EXPECT_EQ(bridgeForceActs(-1e-9, true), 1.0);
}

}  // namespace
}  // namespace wetgran::dem
