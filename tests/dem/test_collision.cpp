// Two-particle head-on collision with the paper's parameters (Eq. 8): the measured
// contact duration and restitution coefficient against the closed forms
// t_c = pi / sqrt(k/m_r - (gamma/2m_r)^2), e_n = exp(-gamma t_c / 2m_r), and against
// the paper's numbers (t_c = 6.14e-4 s, e_n = 0.864).
#include <gtest/gtest.h>

#include <cmath>

#include "dem/interaction/contactDuration.hpp"
#include "dem/engine/demEngine.hpp"

using namespace wetgran::dem;

namespace {

Particles twoParticles(double radius, double density, double speed) {
  Particles p;
  const double m = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  for (int k = 0; k < 2; ++k) {
    p.id.push_back(std::uint64_t(k));
    p.mobility.push_back(Mobility::free);
    p.radius.push_back(radius);
    p.mass.push_back(m);
    p.inertia.push_back(0.4 * m * radius * radius);
    p.position.push_back(Vec3((k == 0 ? -1.0 : 1.0) * (radius + 1e-6), 0.0, 0.0));
    p.velocity.push_back(Vec3((k == 0 ? 1.0 : -1.0) * 0.5 * speed, 0.0, 0.0));
    p.angularVelocity.push_back(Vec3::Zero());
  }
  return p;
}

}  // namespace

TEST(Collision, PaperParametersMatchClosedForm) {
  const double radius = 1e-3, density = 2000.0;
  const double m = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  EXPECT_NEAR(m, 8.378e-6, 1e-9);
  DemEngineSettings s;  // paper defaults: k_n = 110 N/m, gamma_n = 2e-3 kg/s
  s.gravity.setZero();
  s.threads = 1;
  DemEngine sys(s, twoParticles(radius, density, 0.1));
  const double tcClosed = contactDuration(110.0, 2e-3, 0.5 * m);
  const double enClosed = normalRestitution(110.0, 2e-3, 0.5 * m);
  EXPECT_NEAR(tcClosed, 6.14e-4, 0.01 * 6.14e-4);
  EXPECT_NEAR(enClosed, 0.864, 0.01 * 0.864);
  EXPECT_NEAR(sys.timeStep(), tcClosed / 50.0, 1e-15);

  // Measure from the step the overlap appears to the step it disappears, with linear
  // interpolation of the overlap's zero crossings.
  auto overlap = [&]() {
    const auto& p = sys.particles();
    return 2.0 * radius - (p.position[1] - p.position[0]).norm();
  };
  const double vIn = (sys.particles().velocity[1] - sys.particles().velocity[0]).norm();
  double tStart = -1.0, tEnd = -1.0, prev = overlap(), prevT = sys.time();
  for (int k = 0; k < 20000 && tEnd < 0.0; ++k) {
    sys.step();
    const double d = overlap();
    if (prev <= 0.0 && d > 0.0) tStart = prevT + (sys.time() - prevT) * (-prev) / (d - prev);
    if (prev > 0.0 && d <= 0.0) tEnd = prevT + (sys.time() - prevT) * prev / (prev - d);
    prev = d;
    prevT = sys.time();
  }
  ASSERT_GT(tStart, 0.0);
  ASSERT_GT(tEnd, tStart);
  sys.run(10);
  const double vOut = (sys.particles().velocity[1] - sys.particles().velocity[0]).norm();
  EXPECT_NEAR(tEnd - tStart, tcClosed, 0.01 * tcClosed);
  EXPECT_NEAR(vOut / vIn, enClosed, 0.01 * enClosed);
  // Momentum is conserved exactly by the pair force.
  const auto& p = sys.particles();
  EXPECT_NEAR((p.velocity[0] + p.velocity[1]).norm(), 0.0, 1e-15);
}
