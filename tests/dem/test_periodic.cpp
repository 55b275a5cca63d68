// Rotational (sector) periodicity: a particle crossing the seam keeps its speed and
// angular momentum; a contact across the seam (with tangential spring and capillary
// bridge) evolves exactly like the same pair away from it. Also the time-step rule.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/interaction/contactDuration.hpp"
#include "dem/engine/demEngine.hpp"

using namespace wetgran::dem;

namespace {

const double kAlpha = M_PI / 2.0;  // quarter ring
const double kR = 1e-3, kM = 8.378e-6, kJ = 0.4 * kM * kR * kR;

Vec3 rotZ(const Vec3& v, double a) {
  return Vec3(std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y(), v.z());
}

void add(Particles& p, std::uint64_t id, const Vec3& x, const Vec3& v, const Vec3& w) {
  p.id.push_back(id);
  p.mobility.push_back(Mobility::free);
  p.radius.push_back(kR);
  p.mass.push_back(kM);
  p.inertia.push_back(kJ);
  p.position.push_back(x);
  p.velocity.push_back(v);
  p.angularVelocity.push_back(w);
}

DemEngineSettings sector() {
  DemEngineSettings s;
  s.threads = 1;
  s.gravity.setZero();
  s.periodic.kind = PeriodicKind::rotationalZ;
  s.periodic.angle = kAlpha;
  return s;
}

std::size_t slotOf(const DemEngine& sys, std::uint64_t id) {
  const auto& ids = sys.particles().id;
  return std::size_t(std::find(ids.begin(), ids.end(), id) - ids.begin());
}

}  // namespace

TEST(SectorPeriodicity, ParticleCrossingTheSeamKeepsSpeedAndAngularMomentum) {
  const double rho = 50e-3, phi = kAlpha - 0.01;
  const Vec3 x(rho * std::cos(phi), rho * std::sin(phi), 5e-3);
  const Vec3 ePhi(-std::sin(phi), std::cos(phi), 0.0);
  Particles p;
  add(p, 7, x, 0.1 * ePhi + Vec3(0.0, 0.0, 0.01), Vec3(10.0, -20.0, 30.0));
  DemEngine sys(sector(), std::move(p));
  auto angularMomentumZ = [&]() {
    const Particles& q = sys.particles();
    return kM * q.position[0].cross(q.velocity[0]).z() + kJ * q.angularVelocity[0].z();
  };
  const double speed0 = sys.particles().velocity[0].norm();
  const double spin0 = sys.particles().angularVelocity[0].norm();
  const double lz0 = angularMomentumZ();
  sys.run(6000);  // 7 mm along e_phi: well across phi = alpha
  const Vec3 xe = sys.particles().position[0];
  const double phiEnd = std::atan2(xe.y(), xe.x());
  EXPECT_GE(phiEnd, 0.0);
  EXPECT_LT(phiEnd, 0.2) << "the particle was brought back through the seam";
  EXPECT_NEAR(sys.particles().velocity[0].norm(), speed0, 1e-15);
  EXPECT_NEAR(sys.particles().angularVelocity[0].norm(), spin0, 1e-12);
  EXPECT_NEAR(angularMomentumZ(), lz0, 1e-12 * std::abs(lz0));
  EXPECT_GE(sys.rebuildCount(), 2u);
}

TEST(SectorPeriodicity, ContactAcrossTheSeamEqualsTheSamePairInside) {
  // A pair bound by a capillary bridge, sliding and spinning, drifting across phi = 0;
  // the same pair started at phi = alpha/2 never sees the seam.
  const double rho = 50e-3, eps = std::asin((1.0 - 5e-4) * kR / rho);  // overlap 1 um
  auto build = [&](double offset) {
    Particles p;
    const Vec3 e(0.0, 0.0, 5e-3);
    const Vec3 xa = rotZ(Vec3(rho, 0.0, 0.0), -eps) + e, xb = rotZ(Vec3(rho, 0.0, 0.0), eps) + e;
    const Vec3 drift(0.0, 0.05, 0.0);  // carries the pair across the seam
    add(p, 0, rotZ(xa, offset), rotZ(drift + Vec3(0.0, 0.0, 0.02), offset), rotZ(Vec3(5.0, 0.0, 40.0), offset));
    add(p, 1, rotZ(xb, offset), rotZ(drift + Vec3(0.01, 0.0, -0.02), offset), rotZ(Vec3(0.0, -30.0, 0.0), offset));
    DemEngineSettings s = sector();
    s.contact.tangential.friction = 0.5;
    s.capillary.law = CapillaryLaw::willettSimple;
    return DemEngine(s, std::move(p));
  };
  DemEngine seam = build(0.0), inside = build(0.5 * kAlpha);
  double fScale = 0.0;
  std::size_t seamPairs = 0;
  for (int k = 0; k < 3000; ++k) {
    seam.step();
    inside.step();
    const Particles &a = seam.particles(), &b = inside.particles();
    for (std::uint64_t id : {0u, 1u}) {
      const std::size_t ia = slotOf(seam, id), ib = slotOf(inside, id);
      const double fa = a.force[ia].norm(), fb = b.force[ib].norm();
      fScale = std::max(fScale, fb);
      ASSERT_NEAR(fa, fb, 1e-9 * std::max(fScale, 1e-7)) << "step " << k;
      ASSERT_NEAR(a.torque[ia].norm(), b.torque[ib].norm(), 1e-9 * std::max(fScale, 1e-7) * kR);
      ASSERT_NEAR(a.velocity[ia].norm(), b.velocity[ib].norm(), 1e-9);
      ASSERT_NEAR(a.angularVelocity[ia].norm(), b.angularVelocity[ib].norm(), 1e-6);
    }
    const double da = (a.position[0] - a.position[1]).norm();
    if (da > 4.0 * kR) ++seamPairs;  // the two are on opposite sides of the seam
  }
  EXPECT_GT(fScale, 1e-5) << "the pair must interact";
  EXPECT_EQ(seam.bridgeCount(), 1u);
  EXPECT_GT(seamPairs, 100u) << "the pair must straddle the seam for a while";
  // It ends up beyond the seam, on the other side of the sector.
  const Vec3 x0 = seam.particles().position[slotOf(seam, 0)];
  EXPECT_LT(std::atan2(x0.y(), x0.x()), 0.5 * kAlpha);
}

TEST(TimeStep, DefaultIsTcOver50AndAboveTcOver10IsRejected) {
  const double tc = contactDuration(110.0, 2e-3, 0.5 * kM);
  EXPECT_NEAR(chooseTimeStep(0.0, 110.0, 2e-3, kM), tc / 50.0, 1e-18);
  EXPECT_EQ(chooseTimeStep(tc / 10.0, 110.0, 2e-3, kM), tc / 10.0);
  try {
    chooseTimeStep(1.01 * tc / 10.0, 110.0, 2e-3, kM);
    FAIL() << "a step above t_c/10 must be rejected";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t_c/10"), std::string::npos) << what;
    EXPECT_NE(what.find("contact duration"), std::string::npos) << what;
  }
  EXPECT_THROW(chooseTimeStep(-1e-6, 110.0, 2e-3, kM), std::invalid_argument);
  // And through the engine.
  DemEngineSettings s = sector();
  s.timeStep = tc / 5.0;
  Particles p;
  add(p, 0, Vec3(0.05, 0.01, 0.0), Vec3::Zero(), Vec3::Zero());
  EXPECT_THROW(DemEngine(s, std::move(p)), std::invalid_argument);
}
