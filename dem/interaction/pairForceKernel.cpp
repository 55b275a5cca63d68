#include "dem/interaction/pairForceKernel.hpp"

#include <algorithm>
#include <cmath>

#include "dem/interaction/normalSpringDashpot.hpp"
#include "dem/interaction/rollingResistance.hpp"
#include "dem/interaction/ruptureDistance.hpp"
#include "dem/interaction/tangentialForce.hpp"
#include "dem/interaction/torsionResistance.hpp"
#include "dem/interaction/willettSimple.hpp"

namespace wetgran::dem {

PairLaw makePairLaw(const ContactParameters& c, const CapillaryParameters& cap, double dt) {
  PairLaw law;
  law.kn = c.normal.stiffness;
  law.gn = c.normal.damping;
  law.kt = c.tangential.stiffness;
  law.gt = c.tangential.damping;
  law.mu = c.tangential.friction;
  law.kr = c.rolling.stiffness;
  law.mur = c.rolling.friction;
  law.ko = c.torsion.stiffness;
  law.muo = c.torsion.friction;
  law.dt = dt;
  law.capillary = cap.law;
  law.bridgeForce = capillaryLawRow(cap.law).bridgeForce;
  if (cap.law != CapillaryLaw::none) {
    law.contactAngleRad = cap.contactAngle;
    law.surfaceTension = cap.surfaceTension;
    law.cosTheta = std::cos(cap.contactAngle);
    law.bridgeVolume = cap.bridgeVolume;
    law.bridgeDuringOverlap = cap.duringOverlap;
    const RuptureDistanceCoefficients rupture = ruptureDistanceCoefficients(cap);  // Eq. 12
    law.sCritA = rupture.a;
    law.sCritB = rupture.b;
  }
  return law;
}

double capillaryForce(const PairLaw& law, double gap, double radius) {
  return law.bridgeForce ? bridgeForceActs(-gap, law.bridgeDuringOverlap) * law.bridgeForce(law, gap, radius)
                         : 0.0;
}

namespace {

// How a block evaluates the capillary bridges: not at all (dry), Eq. 11 inside the
// vectorised pass, or a scalar pass through the law row's bridge force.
enum class BridgePass { none, willettSimpleVectorised, scalar };

// Block-local copies of the pair data in structure-of-arrays form: the gather pass
// fills them (indirect loads, scalar), the compute pass then runs on contiguous arrays
// only, which vectorises on any x86-64 (SSE2) and widens in the AVX2 and AVX-512F
// variants of computePairBlock.
struct PairScratch {
  alignas(64) double dx[kPairStride], dy[kPairStride], dz[kPairStride];
  alignas(64) double dvx[kPairStride], dvy[kPairStride], dvz[kPairStride];
  alignas(64) double wix[kPairStride], wiy[kPairStride], wiz[kPairStride];
  alignas(64) double wjx[kPairStride], wjy[kPairStride], wjz[kPairStride];
  alignas(64) double ri[kPairStride], rj[kPairStride];
  alignas(64) double cx[kPairStride], cy[kPairStride], cz[kPairStride];
  alignas(64) double br[kPairStride];
};

// Pass 1 of a block: gather, j seen through its image in i's frame (indirect loads,
// into the block's contiguous arrays).
[[gnu::always_inline]] inline void gatherBlock(const PairKernelInput& in, std::size_t k0,
                                               std::size_t m, bool withBridge, PairScratch& b) {
  const double* __restrict x = in.x->data();
  const double* __restrict v = in.v->data();
  const double* __restrict w = in.w->data();
  const double* __restrict rad = in.radius;
  const std::uint32_t* __restrict pi = in.first;
  const std::uint32_t* __restrict pj = in.second;
  const std::uint8_t* __restrict img = in.image;
  const double* __restrict chi = in.tangential->data();
  const std::uint8_t* __restrict bridge = in.bridge;
  const double* cosA = in.images->cosA;
  const double* sinA = in.images->sinA;
  const double* shX = in.images->shiftX;
  for (std::size_t q = 0; q < m; ++q) {
    const std::size_t k = k0 + q;
    const std::size_t i = 3 * std::size_t(pi[k]), j = 3 * std::size_t(pj[k]);
    const int c = img[k];
    const double ca = cosA[c], sa = sinA[c];
    b.dx[q] = x[i] - (ca * x[j] - sa * x[j + 1] + shX[c]);
    b.dy[q] = x[i + 1] - (sa * x[j] + ca * x[j + 1]);
    b.dz[q] = x[i + 2] - x[j + 2];
    b.dvx[q] = v[i] - (ca * v[j] - sa * v[j + 1]);
    b.dvy[q] = v[i + 1] - (sa * v[j] + ca * v[j + 1]);
    b.dvz[q] = v[i + 2] - v[j + 2];
    b.wix[q] = w[i];
    b.wiy[q] = w[i + 1];
    b.wiz[q] = w[i + 2];
    b.wjx[q] = ca * w[j] - sa * w[j + 1];
    b.wjy[q] = sa * w[j] + ca * w[j + 1];
    b.wjz[q] = w[j + 2];
    b.ri[q] = rad[pi[k]];
    b.rj[q] = rad[pj[k]];
    b.cx[q] = chi[3 * k];
    b.cy[q] = chi[3 * k + 1];
    b.cz[q] = chi[3 * k + 2];
    if (withBridge) b.br[q] = bridge[k];
  }
}

// Pass 2 of a block: all pair forces, contiguous arrays only (vectorised): Eq. 7-10 and,
// for willettSimple, Eq. 11-12; springs and bridge states updated in the scratch.
template <BridgePass Pass>
[[gnu::always_inline]] inline void computeBlock(const PairLaw& law, std::size_t m, PairScratch& b,
                                                PairBlockResult& out) {
  const double kn = law.kn, gn = law.gn, kt = law.kt, gt = law.gt, mu = law.mu, dt = law.dt;
  const double invKt = inverseStiffness(kt);
  const double sigma = law.surfaceTension, cosT = law.cosTheta, vb = law.bridgeVolume;
  const double invVb = vb > 0.0 ? 1.0 / vb : 0.0;
  const double sA = law.sCritA, sB = law.sCritB;
  const bool duringOverlap = law.bridgeDuringOverlap;

#pragma omp simd
  for (std::size_t q = 0; q < m; ++q) {
    const double dx = b.dx[q], dy = b.dy[q], dz = b.dz[q];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double invR = 1.0 / r;
    const double nx = dx * invR, ny = dy * invR, nz = dz * invR;
    const double ri = b.ri[q], rj = b.rj[q];
    const double delta = ri + rj - r;  // Eq. 7
    const double on = delta > 0.0 ? 1.0 : 0.0;
    const double ai = ri - 0.5 * delta, aj = rj - 0.5 * delta;
    // Relative velocity of i's contact point with respect to j's.
    const double sx = ai * b.wix[q] + aj * b.wjx[q], sy = ai * b.wiy[q] + aj * b.wjy[q],
                 sz = ai * b.wiz[q] + aj * b.wjz[q];
    const double vrx = b.dvx[q] - (sy * nz - sz * ny);
    const double vry = b.dvy[q] - (sz * nx - sx * nz);
    const double vrz = b.dvz[q] - (sx * ny - sy * nx);
    const double vn = vrx * nx + vry * ny + vrz * nz;
    const double vtx = vrx - vn * nx, vty = vry - vn * ny, vtz = vrz - vn * nz;
    // Eq. 8, gated on contact (vn > 0 = separating).
    const double fn = on * normalSpringDashpotForce(kn, gn, delta, vn);
    // Eq. 9-10: the spring, then the force on the Coulomb limit of the mechanical
    // normal force; both dropped when the pair is not in contact.
    double cx = b.cx[q], cy = b.cy[q], cz = b.cz[q];
    double ftx, fty, ftz;
    tangentialSpringForce(cx, cy, cz, ftx, fty, ftz, nx, ny, nz, vtx, vty, vtz, dt, fn, kt, invKt,
                          gt, mu);
    ftx *= on;
    fty *= on;
    ftz *= on;
    b.cx[q] = on * cx;
    b.cy[q] = on * cy;
    b.cz[q] = on * cz;
    // Eq. 11-12: bridge formed at contact, kept while s <= s_crit; its force in an
    // overlap only if it acts during one (a select: the factor is 1 by default).
    double fc = 0.0;
    if constexpr (Pass == BridgePass::willettSimpleVectorised) {
      const double rb = bridgeRadius(ri, rj);
      const double intact = bridgeIntact(delta, b.br[q] != 0.0, sA, sB, rb) ? 1.0 : 0.0;
      b.br[q] = intact;
      const double acts = intact * bridgeForceActs(delta, duringOverlap);
      fc = acts * willettSimpleForce(-delta, rb, sigma, cosT, rb * invVb);
    }
    const double fnet = fn - fc;  // capillary attraction acts along -n on i
    out.fx[q] = fnet * nx + ftx;
    out.fy[q] = fnet * ny + fty;
    out.fz[q] = fnet * nz + ftz;
    // Torques l x f_t with l_i = -a_i n, l_j = +a_j n and f_j = -f_t.
    const double nfx = ny * ftz - nz * fty, nfy = nz * ftx - nx * ftz, nfz = nx * fty - ny * ftx;
    out.tix[q] = -ai * nfx;
    out.tiy[q] = -ai * nfy;
    out.tiz[q] = -ai * nfz;
    out.tjx[q] = -aj * nfx;
    out.tjy[q] = -aj * nfy;
    out.tjz[q] = -aj * nfz;
  }

}

// Any other capillary law (the full Willett form: logs and exps), a scalar pass over
// the block through its row's bridge force (contactLaws.cpp).
[[gnu::always_inline]] inline void scalarBridgeBlock(const PairLaw& law, std::size_t m,
                                                     PairScratch& b, PairBlockResult& out) {
  const double sA = law.sCritA, sB = law.sCritB;
  for (std::size_t q = 0; q < m; ++q) {
    const double dx = b.dx[q], dy = b.dy[q], dz = b.dz[q];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double ri = b.ri[q], rj = b.rj[q], rb = bridgeRadius(ri, rj);
    const double delta = ri + rj - r, s = -delta;
    const bool intact = bridgeIntact(delta, b.br[q] != 0.0, sA, sB, rb);
    b.br[q] = intact ? 1.0 : 0.0;
    if (!intact) continue;
    const double fc = capillaryForce(law, s, rb) / r;
    out.fx[q] -= fc * dx;
    out.fy[q] -= fc * dy;
    out.fz[q] -= fc * dz;
  }
}

// Rolling and torsion resistance (off by default): a scalar pass over the block.
[[gnu::always_inline]] inline void rollingTorsionBlock(const PairLaw& law, const PairKernelInput& in,
                                                       std::size_t k0, std::size_t m,
                                                       PairBlockResult& out) {
  const double* __restrict rad = in.radius;
  const std::uint32_t* __restrict pi = in.first;
  const std::uint32_t* __restrict pj = in.second;
  const std::uint8_t* __restrict img = in.image;
  for (std::size_t q = 0; q < m; ++q) {
    const std::size_t k = k0 + q;
    const std::uint32_t i = pi[k], j = pj[k];
    const int c = img[k];
    const Vec3* X = in.x;
    const Vec3* V = in.v;
    const Vec3* W = in.w;
    const Vec3 d = X[i] - in.images->position(X[j], c);
    const double r = d.norm();
    const double delta = rad[i] + rad[j] - r;
    const Vec3 n = d / r;
    const Vec3 wrel = W[i] - in.images->vector(W[j], c);
    const double reff = rad[i] * rad[j] / (rad[i] + rad[j]);
    const double vn = (V[i] - in.images->vector(V[j], c)).dot(n);
    const double fn = delta > 0.0 ? normalSpringDashpotForce(law.kn, law.gn, delta, vn) : 0.0;
    Vec3 t = Vec3::Zero();
    if (in.rolling) {
      if (delta > 0.0)
        t += rollingTorque(in.rolling[k], n, wrel, reff, law.dt, fn, law.kr, law.mur);
      else
        in.rolling[k].setZero();
    }
    if (in.torsion) {
      if (delta > 0.0)
        t += torsionTorque(in.torsion[k], n, wrel, reff, law.dt, fn, law.ko, law.muo);
      else
        in.torsion[k].setZero();
    }
    out.tix[q] += t.x();
    out.tiy[q] += t.y();
    out.tiz[q] += t.z();
    out.tjx[q] -= t.x();
    out.tjy[q] -= t.y();
    out.tjz[q] -= t.z();
  }
}

template <BridgePass Pass>
[[gnu::always_inline]] inline void pairBlock(const PairLaw& law, const PairKernelInput& in,
                                             std::size_t k0, std::size_t k1, PairBlockResult& out) {
  thread_local PairScratch scratch;
  PairScratch& b = scratch;
  double* __restrict chi = in.tangential->data();
  std::uint8_t* __restrict bridge = in.bridge;
  const std::size_t m = k1 - k0;
  gatherBlock(in, k0, m, Pass != BridgePass::none, b);
  computeBlock<Pass>(law, m, b, out);
  if constexpr (Pass == BridgePass::scalar) scalarBridgeBlock(law, m, b, out);
  // Write the histories back.
  for (std::size_t q = 0; q < m; ++q) {
    const std::size_t k = k0 + q;
    chi[3 * k] = b.cx[q];
    chi[3 * k + 1] = b.cy[q];
    chi[3 * k + 2] = b.cz[q];
    if constexpr (Pass != BridgePass::none) bridge[k] = b.br[q] != 0.0 ? 1 : 0;
  }
  if (in.rolling || in.torsion) rollingTorsionBlock(law, in, k0, m, out);
}

}  // namespace

// The kernel is compiled once per instruction set and the CPU picks one at load time
// (GCC function multi-versioning through ifunc): the default build runs on any x86-64
// and still computes 4 or 8 pairs per instruction where AVX2 or AVX-512 is present.
// pairBlock is inlined into each clone, so each gets its own vectorised loops.
// A -march=native build (WETGRAN_NATIVE) needs no clones.
// CMake option WETGRAN_KERNEL_VARIANTS (on by default); off gives the SSE2 variant
// only. Without FMA (dem/interaction/CMakeLists.txt) all variants give the same bits.
#if defined(WETGRAN_KERNEL_VARIANTS) && defined(__x86_64__) && defined(__GNUC__) && \
    !defined(__clang__) && !defined(WETGRAN_NATIVE_BUILD)
#define WETGRAN_PAIR_KERNEL_CLONES 1
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void computePairBlock(const PairLaw& law, const PairKernelInput& in, std::size_t k0,
                      std::size_t k1, PairBlockResult& out) {
  switch (law.capillary) {
    case CapillaryLaw::none:
      pairBlock<BridgePass::none>(law, in, k0, k1, out);
      break;
    case CapillaryLaw::willettSimple:
      pairBlock<BridgePass::willettSimpleVectorised>(law, in, k0, k1, out);
      break;
    default:  // every other capillary law: its row's bridge force, scalar
      pairBlock<BridgePass::scalar>(law, in, k0, k1, out);
      break;
  }
}

std::string pairKernelInstructionSet() {
#if defined(WETGRAN_PAIR_KERNEL_CLONES)
  // The same order as GCC's resolver: the widest set the CPU supports.
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return "AVX-512F variant (chosen at run time)";
  if (__builtin_cpu_supports("avx2")) return "AVX2 variant (chosen at run time)";
  return "x86-64 baseline (SSE2) variant (chosen at run time)";
#elif defined(WETGRAN_NATIVE_BUILD)
  return "one variant, compiled for the build machine (-march=native)";
#else
  return "one variant, the x86-64 baseline (SSE2): WETGRAN_KERNEL_VARIANTS=OFF";
#endif
}

}  // namespace wetgran::dem
