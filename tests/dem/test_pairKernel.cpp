// The block kernel (pairForceKernel.cpp) against the laws called pair by pair
// (normalSpringDashpot.hpp Eq. 8, tangentialForce.hpp Eq. 9-10), for a full block of pairs
// with j seen through every image of a periodic sector. The kernel is compiled in
// several instruction-set variants and vectorised; small cases (one or two pairs)
// run only its scalar remainder, so this test fills whole vectors, and ends blocks
// mid-vector. It runs the variant this CPU selects (wetgran-bench prints which).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "dem/interaction/pairForceKernel.hpp"
#include "dem/interaction/normalSpringDashpot.hpp"
#include "dem/interaction/tangentialForce.hpp"

namespace wetgran::dem {
namespace {

struct Reference {
  Vec3 force, torqueI, torqueJ, spring;
};

// One pair in i's frame, j's data already mapped through its image.
Reference referencePair(const PairLaw& law, const Vec3& xi, const Vec3& xj, const Vec3& vi,
                        const Vec3& vj, const Vec3& wi, const Vec3& wj, double ri, double rj,
                        Vec3 spring) {
  const Vec3 d = xi - xj;
  const double r = d.norm();
  const Vec3 n = d / r;
  const double delta = ri + rj - r;  // Eq. 7
  Reference out{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  if (!(delta > 0.0)) return out;  // no contact: no force, the spring is dropped
  const double ai = ri - 0.5 * delta, aj = rj - 0.5 * delta;
  const Vec3 vr = vi - vj - (ai * wi + aj * wj).cross(n);
  const double vn = vr.dot(n);
  const Vec3 vt = vr - vn * n;
  const double fn = normalSpringDashpotForce(law.kn, law.gn, delta, vn);  // Eq. 8
  Vec3 ft;  // Eq. 9-10
  tangentialSpringForce(spring.x(), spring.y(), spring.z(), ft.x(), ft.y(), ft.z(), n.x(), n.y(),
                        n.z(), vt.x(), vt.y(), vt.z(), law.dt, fn, law.kt,
                        inverseStiffness(law.kt), law.gt, law.mu);
  out.force = fn * n + ft;
  out.torqueI = (-ai * n).cross(ft);
  out.torqueJ = (-aj * n).cross(ft);
  out.spring = spring;
  return out;
}

void expectNear(const Vec3& kernel, const Vec3& reference, double scale, const char* what, std::size_t q) {
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(kernel(a), reference(a), 1e-9 * scale) << what << " of pair " << q << ", component " << a;
}

struct KernelCase {
  double friction;     // 0.01 (paper: most contacts slide), 0.5 (most stick)
  std::size_t offset;  // first pair of the block in the list
  std::size_t pairs;   // block length: a full block, and lengths that end mid-vector
};

class PairKernel : public ::testing::TestWithParam<KernelCase> {};

TEST_P(PairKernel, FullBlockMatchesTheScalarLaws) {
  ContactParameters contact;
  const KernelCase param = GetParam();
  contact.tangential.friction = param.friction;
  const PairLaw law = makePairLaw(contact, CapillaryParameters{}, 1.2e-5);
  PeriodicBoundary sector;
  sector.kind = PeriodicKind::rotationalZ;
  sector.angle = M_PI / 6.0;
  const ImageTable images(sector);

  // The list holds 17 pairs more after the block: a kernel that writes past its end
  // would corrupt the springs of the next block.
  const std::size_t k0 = param.offset, m = param.pairs, total = k0 + m + 17;
  const double radius = 1e-3;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto randomVec = [&](double scale) { return Vec3(scale * unit(rng), scale * unit(rng), scale * unit(rng)); };

  std::vector<Vec3> x(2 * total), v(2 * total), w(2 * total), spring(total);
  std::vector<double> rad(2 * total);
  std::vector<std::uint32_t> first(total), second(total);
  std::vector<std::uint8_t> image(total), bridge(total, 0);
  std::vector<Reference> expected(total);
  for (std::size_t q = 0; q < total; ++q) {
    const std::size_t i = 2 * q, j = 2 * q + 1;
    const int code = int(q % 3);
    rad[i] = radius * (1.0 + 0.1 * unit(rng));
    rad[j] = radius * (1.0 + 0.1 * unit(rng));
    const double phi = sector.angle * 0.5 * (1.0 + unit(rng));
    x[i] = Vec3(0.05 * std::cos(phi), 0.05 * std::sin(phi), 0.01 * (1.0 + unit(rng)));
    // Partner's image at a gap between -5 % (overlap) and +10 % of a radius.
    const Vec3 dir = randomVec(1.0).normalized();
    const double gap = radius * (0.025 + 0.075 * unit(rng));
    const Vec3 xjImage = x[i] - (rad[i] + rad[j] + gap) * dir;
    const Vec3 vjImage = randomVec(0.01), wjImage = randomVec(10.0);
    v[i] = randomVec(0.01);
    w[i] = randomVec(10.0);
    // Store j at its home position: the inverse of the image's rotation.
    x[j] = images.vectorInverse(xjImage, code);
    v[j] = images.vectorInverse(vjImage, code);
    w[j] = images.vectorInverse(wjImage, code);
    spring[q] = randomVec(2e-5);
    first[q] = std::uint32_t(i);
    second[q] = std::uint32_t(j);
    image[q] = std::uint8_t(code);
    expected[q] = referencePair(law, x[i], xjImage, v[i], vjImage, w[i], wjImage, rad[i], rad[j], spring[q]);
  }

  PairKernelInput in;
  in.x = x.data();
  in.v = v.data();
  in.w = w.data();
  in.radius = rad.data();
  in.first = first.data();
  in.second = second.data();
  in.image = image.data();
  in.images = &images;
  in.tangential = spring.data();
  in.bridge = bridge.data();
  in.rolling = nullptr;
  in.torsion = nullptr;
  const std::vector<Vec3> springBefore = spring;
  auto out = std::make_unique<PairBlockResult>();
  computePairBlock(law, in, k0, k0 + m, *out);

  std::size_t contacts = 0, sliding = 0;
  for (std::size_t k = k0; k < k0 + m; ++k) {
    const std::size_t q = k - k0;  // index in the block's results
    const Reference& e = expected[k];
    const double scale = std::max(e.force.norm(), 1e-12);
    expectNear(Vec3(out->fx[q], out->fy[q], out->fz[q]), e.force, scale, "force", q);
    expectNear(Vec3(out->tix[q], out->tiy[q], out->tiz[q]), e.torqueI, scale * radius, "torque on i", q);
    expectNear(Vec3(out->tjx[q], out->tjy[q], out->tjz[q]), e.torqueJ, scale * radius, "torque on j", q);
    expectNear(spring[k], e.spring, std::max(e.spring.norm(), 1e-12), "spring", q);
    if (e.force.norm() > 0.0) ++contacts;
    const Vec3 n = (x[first[k]] - images.position(x[second[k]], image[k])).normalized();
    const double fn = e.force.dot(n);
    const Vec3 ft = e.force - fn * n;
    if (ft.norm() >= law.mu * fn * (1.0 - 1e-12) && fn > 0.0) ++sliding;
  }
  // The block must exercise contacts and gaps, sliding and sticking alike.
  EXPECT_GT(contacts, m / 5);
  EXPECT_LT(contacts, m);
  // Pairs outside [k0, k0 + m) are not the block's: their springs stay as they were.
  for (std::size_t k = 0; k < total; ++k)
    if (k < k0 || k >= k0 + m) {
      EXPECT_EQ(spring[k], springBefore[k]) << "pair " << k;
    }
  if (param.friction < 0.1) EXPECT_GT(sliding, contacts / 2);
  else EXPECT_LT(sliding, contacts / 2);
}

INSTANTIATE_TEST_SUITE_P(Blocks, PairKernel,
                         ::testing::Values(KernelCase{0.01, 0, kPairBlock}, KernelCase{0.5, 0, kPairBlock},
                                           KernelCase{0.01, 5, kPairBlock - 5},
                                           KernelCase{0.01, 3, 13}, KernelCase{0.5, 7, 437}));

}  // namespace
}  // namespace wetgran::dem
