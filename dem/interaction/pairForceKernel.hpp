#pragma once
// The hot loop: forces of a block of listed pairs (Eq. 6-11) in one pass that GCC can
// vectorise (no calls, branches as selects), results written to block arrays; the
// caller then adds them to the particles in a scalar pass (DESIGN.md, "Performance
// notes": the two-pass loop over blocks of ~1024 pairs).
//
// Geometry of a pair (i, j) with j seen through its periodic image Q (rotation about z
// and/or shift along x): n points from j to i, delta = R_i + R_j - |x_i - Q x_j| (Eq. 7),
// the contact point is common to both, at a_i = R_i - delta/2 from i and
// a_j = R_j - delta/2 from j, so that l_ij x f_ij + l_ji x f_ji conserves angular
// momentum (Eq. 5). Everything is computed in i's frame; the caller rotates j's share
// back through Q^-1.
#include <cstddef>
#include <cstdint>
#include <string>

#include "dem/interaction/contactLaws.hpp"
#include "dem/core/vector.hpp"
#include "dem/geometry/periodicBoundary.hpp"
#include "dem/interaction/willettFull.hpp"

namespace wetgran::dem {

constexpr std::size_t kPairBlock = 1024;
// Length of each block array: one cache line more than the block, so that the arrays
// of a block do not start at multiples of 4 KiB. At exactly 8 KiB apart, element q of
// every array falls into the same L1 set and the ~30 streams of the gather and compute
// passes evict each other (measured with wetgran-bench, peer slab: the step took 2.1
// times as long).
constexpr std::size_t kPairStride = kPairBlock + 8;

struct PairLaw {
  double kn = 0, gn = 0, kt = 0, gt = 0, mu = 0;
  double dt = 0;
  CapillaryLaw capillary = CapillaryLaw::none;
  double surfaceTension = 0, cosTheta = 1, bridgeVolume = 0;
  double sCritA = 0, sCritB = 0;  // s_crit(R) = A + B / R (Eq. 12 rearranged)
  WillettFullCoefficients full;   // only for willettFull, monodisperse coefficients
  bool fullPerPair = false;       // polydisperse: recompute f1..f4 per pair
  double contactAngleRad = 0;
  bool bridgeDuringOverlap = true;  // bridgeForceActs (ruptureDistance.hpp)
  // The capillary row's force (contactLaws.cpp): the kernel's scalar pass and the
  // contact records call it; null when dry.
  double (*bridgeForce)(const PairLaw&, double gap, double radius) = nullptr;
  // Rolling / torsion resistance (zero = off).
  double kr = 0, mur = 0, ko = 0, muo = 0;
};

PairLaw makePairLaw(const ContactParameters& c, const CapillaryParameters& cap, double dt);

// Block outputs in i's frame: force on i, torque on i, torque on j's image.
struct PairBlockResult {
  alignas(64) double fx[kPairStride], fy[kPairStride], fz[kPairStride];
  alignas(64) double tix[kPairStride], tiy[kPairStride], tiz[kPairStride];
  alignas(64) double tjx[kPairStride], tjy[kPairStride], tjz[kPairStride];
};

struct PairKernelInput {
  const Vec3* x;
  const Vec3* v;
  const Vec3* w;
  const double* radius;
  const std::uint32_t* first;
  const std::uint32_t* second;
  const std::uint8_t* image;
  const ImageTable* images;
  Vec3* tangential;      // per pair, updated
  std::uint8_t* bridge;  // per pair, updated
  Vec3* rolling;         // per pair or null
  Vec3* torsion;         // per pair or null
};

// Pairs [k0, k1), k1 - k0 <= kPairBlock; result index = k - k0.
void computePairBlock(const PairLaw& law, const PairKernelInput& in, std::size_t k0,
                      std::size_t k1, PairBlockResult& out);

// Which compiled variant of computePairBlock runs on this CPU (see the .cpp), for the
// benchmark's header.
std::string pairKernelInstructionSet();

// Capillary force magnitude of an intact bridge for gap s (s > 0 separated, <= 0 in
// contact) and radius R; zero in an overlap (s < 0) unless the bridge acts during it.
double capillaryForce(const PairLaw& law, double gap, double radius);

}  // namespace wetgran::dem
