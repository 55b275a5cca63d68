// Tangential law (Eq. 9-10): a sphere pushed along a glued wall particle under a normal
// load slides with the friction force on the Coulomb limit and sticks below it; and
// energy conservation of the elastic laws with velocity Verlet.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/engine/demEngine.hpp"

using namespace wetgran::dem;

namespace {

void add(Particles& p, std::uint64_t id, Mobility mob, double r, double m, double inertia,
         const Vec3& x, const Vec3& v = Vec3::Zero()) {
  p.id.push_back(id);
  p.mobility.push_back(mob);
  p.radius.push_back(r);
  p.mass.push_back(m);
  p.inertia.push_back(inertia);
  p.position.push_back(x);
  p.velocity.push_back(v);
  p.angularVelocity.push_back(Vec3::Zero());
}

// A 1 mm sphere (rotation locked by a huge inertia, so it cannot roll) resting on a
// glued particle of 1 m radius (locally flat), loaded by a body force with a normal
// part g_n and a tangential part g_t. Returns the ratio |f_t| / f_n of the contact and
// the sphere's tangential speed after `steps` steps.
struct PushResult {
  double ratio, speed, ft, fn;
};

PushResult push(double gt, int steps) {
  const double r = 1e-3, big = 1.0, m = 8.378e-6;
  DemEngineSettings s;
  s.threads = 1;
  s.gravity = Vec3(gt, 0.0, -9.81);
  s.contact.tangential.friction = 0.3;
  Particles p;
  add(p, 0, Mobility::staticWall, big, 1.0, 1.0, Vec3(0.0, 0.0, -big));
  const double delta0 = m * 9.81 / s.contact.normal.stiffness;
  add(p, 1, Mobility::free, r, m, 1e30, Vec3(0.0, 0.0, r - delta0));
  DemEngine sys(s, std::move(p));
  sys.run(steps);
  const auto contacts = sys.contacts();
  EXPECT_EQ(contacts.size(), 1u);
  const ContactRecord& c = contacts.at(0);
  const Vec3 n = (c.branchI.normalized()) * -1.0;  // from the wall particle to the sphere... as seen from i
  const Vec3 fOnSphere = c.i == 1 || sys.particles().id[c.i] == 1 ? c.force : Vec3(-c.force);
  const Vec3 normal = sys.particles().id[c.i] == 1 ? Vec3(-c.branchI.normalized()) : Vec3(c.branchI.normalized());
  (void)n;
  const double fn = fOnSphere.dot(normal);
  const double ft = (fOnSphere - fn * normal).norm();
  const std::size_t sphere = sys.particles().id[0] == 1 ? 0 : 1;
  const Vec3 v = sys.particles().velocity[sphere];
  return {ft / fn, (v - v.dot(normal) * normal).norm(), ft, fn};
}

}  // namespace

TEST(Tangential, SlidesAtCoulombLimitAboveIt) {
  // Pull 2x the friction limit: the sphere slides and accelerates; the friction force
  // stays exactly on the Coulomb limit mu_C f_n (Eq. 10).
  const PushResult res = push(2.0 * 0.3 * 9.81, 4000);
  EXPECT_NEAR(res.ratio, 0.3, 1e-9);
  EXPECT_GT(res.speed, 0.1 * 0.3 * 9.81 * 4000 * 1.2e-5);
}

TEST(Tangential, SticksBelowCoulombLimit) {
  // Pull half the friction limit: the spring takes the load, the sphere comes to rest
  // at a finite displacement, and the friction force balances the pull.
  const PushResult res = push(0.5 * 0.3 * 9.81, 40000);
  EXPECT_LT(res.ratio, 0.3);
  EXPECT_NEAR(res.ft, 8.378e-6 * 0.5 * 0.3 * 9.81, 1e-3 * 8.378e-6 * 0.5 * 0.3 * 9.81);
  EXPECT_LT(res.speed, 1e-5);
}

TEST(Tangential, PlanarWallUsesTheSameLaw) {
  // The same push on a planar wall: sliding at mu_C times the normal load.
  const double r = 1e-3, m = 8.378e-6, mu = 0.3;
  DemEngineSettings s;
  s.threads = 1;
  s.contact.tangential.friction = mu;
  s.gravity = Vec3(2.0 * mu * 9.81, 0.0, -9.81);
  s.walls.push_back(PlanarWall{Vec3::UnitZ(), 0.0, Vec3::Zero()});
  Particles p;
  add(p, 0, Mobility::free, r, m, 1e30, Vec3(0.0, 0.0, r - m * 9.81 / 110.0));
  DemEngine sys(s, std::move(p));
  sys.run(4000);
  // Net force on the sphere: m g_t - mu N along x, N = m g along z balanced.
  const Vec3 f = sys.particles().force[0];
  EXPECT_NEAR(f.x(), m * (2.0 * mu * 9.81) - mu * m * 9.81, 1e-6 * m * mu * 9.81);
}

TEST(Energy, ConservedWithoutDampingAndFriction) {
  // A small gas of elastic spheres (no damping, no friction, no gravity) in a box of
  // planar walls, colliding many times over 10 000 steps: the total energy, kinetic
  // plus elastic (1/2 k delta^2 per contact), stays within 1e-6. Velocity Verlet's
  // energy error is bounded and of order (omega dt)^2: about 2e-4 at the default
  // t_c/50, so this test resolves contacts with dt = t_c/1000.
  DemEngineSettings s;
  s.threads = 1;
  s.gravity.setZero();
  s.contact.normal.damping = 0.0;
  s.contact.tangential.damping = 0.0;
  s.contact.tangential.friction = 0.0;
  s.contact.tangential.stiffness = 0.0;
  const double L = 8e-3, r = 1e-3, m = 8.378e-6;
  s.timeStep = M_PI / std::sqrt(110.0 / (0.5 * m)) / 1000.0;  // t_c / 1000
  for (int a = 0; a < 3; ++a) {
    Vec3 n = Vec3::Zero();
    n[a] = 1.0;
    s.walls.push_back(PlanarWall{n, 0.0, Vec3::Zero()});
    s.walls.push_back(PlanarWall{-n, -L, Vec3::Zero()});
  }
  Particles p;
  std::uint64_t id = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const Vec3 x(1.4e-3 + 2.6e-3 * i, 1.4e-3 + 2.6e-3 * j, 1.4e-3 + 2.6e-3 * k);
        const Vec3 v(std::sin(1.0 + id), std::cos(2.0 + 3 * id), std::sin(5.0 * id));
        add(p, id++, Mobility::free, r, m, 0.4 * m * r * r, x, 1.0 * v);
      }
  DemEngine sys(s, std::move(p));
  auto energy = [&]() {
    const Particles& q = sys.particles();
    double e = sys.kineticEnergy();
    for (std::size_t i = 0; i < q.size(); ++i) {
      for (std::size_t j = i + 1; j < q.size(); ++j) {
        const double d = 2.0 * r - (q.position[i] - q.position[j]).norm();
        if (d > 0.0) e += 0.5 * 110.0 * d * d;
      }
      for (int a = 0; a < 3; ++a) {
        const double lo = r - q.position[i][a], hi = q.position[i][a] + r - L;
        if (lo > 0.0) e += 0.5 * 110.0 * lo * lo;
        if (hi > 0.0) e += 0.5 * 110.0 * hi * hi;
      }
    }
    return e;
  };
  const double e0 = energy();
  double worst = 0.0;
  std::size_t collisions = 0;
  std::size_t wasInContact = 0;
  for (int k = 0; k < 10000; ++k) {
    sys.step();
    const std::size_t now = sys.contactCount();
    if (now > wasInContact) collisions += now - wasInContact;
    wasInContact = now;
    worst = std::max(worst, std::abs(energy() - e0) / e0);
  }
  EXPECT_GT(collisions, 20u) << "the test must actually collide";
  EXPECT_LT(worst, 1e-6);
  std::printf("max relative energy error over 10000 steps: %.3g\n", worst);
}
