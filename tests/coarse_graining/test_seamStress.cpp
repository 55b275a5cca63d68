// Contact stress across the periodic seam (issue 10, item 1): the same compressed,
// sliding pair with a capillary bridge, inside a 30 degree sector and straddling its
// seam, gives the same cylindrical contact and capillary stress (Eq. 15). The
// engine's records give the force on i in i's frame and j's branch vector in j's own
// frame; j's half of -f (x) l must use j's force in j's frame too.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/coarse_graining/cellSums.hpp"
#include "dem/engine/demEngine.hpp"

using namespace wetgran::dem;
using namespace wetgran::dem::cg;

namespace {

const double kAlpha = M_PI / 6.0;  // 30 degree sector
const double kR = 1e-3, kM = 8.378e-6, kJ = 0.4 * kM * kR * kR;
const double kRho = 50e-3, kZ = 5e-3;

Vec3 rotZ(const Vec3& v, double a) {
  return Vec3(std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y(), v.z());
}

void add(Particles& p, std::uint64_t id, const Vec3& x, const Vec3& v) {
  p.id.push_back(id);
  p.mobility.push_back(Mobility::free);
  p.radius.push_back(kR);
  p.mass.push_back(kM);
  p.inertia.push_back(kJ);
  p.position.push_back(x);
  p.velocity.push_back(v);
  p.angularVelocity.push_back(Vec3(0.0, 0.0, 20.0));
}

// The pair centred on phi = offset, along e_phi, overlap 10 um; j slides along z.
Snapshot pairAt(double offset) {
  const double eps = std::asin((1.0 - 5e-3) * kR / kRho);
  Particles p;
  add(p, 0, rotZ(Vec3(kRho, 0.0, kZ), offset - eps), Vec3::Zero());
  add(p, 1, rotZ(Vec3(kRho, 0.0, kZ), offset + eps), rotZ(Vec3(0.01, 0.0, 0.02), offset + eps));
  DemEngineSettings s;
  s.threads = 1;
  s.gravity.setZero();
  s.periodic.kind = PeriodicKind::rotationalZ;
  s.periodic.angle = kAlpha;
  s.contact.tangential.friction = 0.5;
  s.capillary.law = CapillaryLaw::willettSimple;
  const DemEngine sys(s, std::move(p));
  Snapshot snap;
  static_cast<Particles&>(snap) = sys.particles();
  snap.contacts = sys.contacts();
  return snap;
}

struct Moments {
  Mat3 contact, capillary;
};

Moments depositedMoments(const Snapshot& s, AveragingKernel kind, double width) {
  const CylindricalGrid grid(40e-3, 20e-3, 1, 0.0, 10e-3, 1, kAlpha);
  CellSums sums(grid.size());
  depositSnapshot(s, grid, Kernel(kind, width), sums);
  return {sums.contactMoment[0], sums.capillaryMoment[0]};
}

}  // namespace

TEST(SeamStress, PairAcrossTheSeamGivesTheStressOfThePairInside) {
  const Snapshot inside = pairAt(0.5 * kAlpha), seam = pairAt(0.0);
  ASSERT_EQ(inside.contacts.size(), 1u);
  ASSERT_EQ(seam.contacts.size(), 1u);
  // The seam pair is listed through the image: its particles lie at opposite ends.
  EXPECT_GT((seam.position[0] - seam.position[1]).norm(), 10 * kR);
  ASSERT_GT(seam.contacts[0].capillaryForce.norm(), 0.0) << "the pair needs a bridge";
  for (const auto& [kind, width] : {std::pair{AveragingKernel::centreInVolume, 0.0},
                                    std::pair{AveragingKernel::gauss, 2e-3}}) {
    const Moments a = depositedMoments(inside, kind, width), b = depositedMoments(seam, kind, width);
    const double scale = a.contact.norm(), capScale = a.capillary.norm();
    ASSERT_GT(std::abs(a.contact(1, 1)), 0.0);
    ASSERT_GT(std::abs(a.contact(0, 1)) + std::abs(a.contact(1, 2)), 0.0);
    EXPECT_LT((a.contact - b.contact).norm(), 1e-12 * scale)
        << kernelName(kind) << ": contact moment inside\n" << a.contact << "\nacross the seam\n" << b.contact;
    EXPECT_LT((a.capillary - b.capillary).norm(), 1e-12 * capScale)
        << kernelName(kind) << ": capillary moment inside\n" << a.capillary << "\nacross the seam\n"
        << b.capillary;
  }
}
