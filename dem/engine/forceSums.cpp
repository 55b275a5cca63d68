#include "dem/engine/forceSums.hpp"

#include <algorithm>

#include "dem/engine/wallContacts.hpp"

namespace wetgran::dem {

ForceSums::ForceSums(int threads) : threads_(threads), spills_(threads) {
  for (int t = 0; t < threads; ++t) blocks_.emplace_back(new PairBlockResult);
}

void ForceSums::computeInRegion(Particles& p, const ForceSumsInput& in, int tid, int nt) {
  for (int t = tid; t < threads_; t += nt) sumRange(p, in, t);
#pragma omp barrier
  for (int t = tid; t < threads_; t += nt) mergeSpills(p, in, t);
}

// Gravity, then the pair blocks of range t (into i's sums, j's where j is in the range,
// else the spill buffer), then the range's wall contacts.
void ForceSums::sumRange(Particles& p, const ForceSumsInput& in, int t) {
  const NeighbourList& list = *in.list;
  const ImageTable& images = *in.images;
  PairKernelInput k;
  k.x = p.position.data();
  k.v = p.velocity.data();
  k.w = p.angularVelocity.data();
  k.radius = p.radius.data();
  k.first = list.first.data();
  k.second = list.second.data();
  k.image = list.image.data();
  k.images = &images;
  k.tangential = in.histories->tangential.data();
  k.bridge = in.histories->bridge.data();
  k.rolling = in.withRolling ? in.histories->rolling.data() : nullptr;
  k.torsion = in.withTorsion ? in.histories->torsion.data() : nullptr;
  const Vec3 g = in.gravity;
  const std::size_t lo = in.ranges->particles[t], hi = in.ranges->particles[t + 1];
  for (std::size_t i = lo; i < hi; ++i) {
    p.force[i] = p.mobility[i] == Mobility::free ? Vec3(p.mass[i] * g) : Vec3::Zero();
    p.torque[i].setZero();
  }
  std::vector<Spill>& spill = spills_[t];
  spill.clear();
  PairBlockResult& out = *blocks_[t];
  const std::size_t kEnd = list.rowStart[hi];
  for (std::size_t k0 = list.rowStart[lo]; k0 < kEnd; k0 += kPairBlock) {
    const std::size_t k1 = std::min(kEnd, k0 + kPairBlock);
    computePairBlock(*in.law, k, k0, k1, out);
    for (std::size_t q = 0; q < k1 - k0; ++q) {
      const std::size_t pair = k0 + q;
      const std::uint32_t i = list.first[pair], j = list.second[pair];
      const Vec3 f(out.fx[q], out.fy[q], out.fz[q]);
      p.force[i] += f;
      p.torque[i] += Vec3(out.tix[q], out.tiy[q], out.tiz[q]);
      const int c = list.image[pair];
      const Vec3 fj = c ? Vec3(-images.vectorInverse(f, c)) : Vec3(-f);
      const Vec3 tj(out.tjx[q], out.tjy[q], out.tjz[q]);
      const Vec3 tjh = c ? images.vectorInverse(tj, c) : tj;
      if (j < hi) {
        p.force[j] += fj;
        p.torque[j] += tjh;
      } else {
        spill.push_back({j, fj, tjh});
      }
    }
  }
  for (std::size_t w = in.ranges->walls[t]; w < in.ranges->walls[t + 1]; ++w)
    addWallForce(p, *in.wallContacts, w, *in.walls, *in.contact, in.law->dt);
}

// Spills into range t, sources in thread order: deterministic.
void ForceSums::mergeSpills(Particles& p, const ForceSumsInput& in, int t) const {
  const std::size_t lo = in.ranges->particles[t], hi = in.ranges->particles[t + 1];
  for (int src = 0; src < t; ++src)
    for (const Spill& e : spills_[src])
      if (e.j >= lo && e.j < hi) {
        p.force[e.j] += e.f;
        p.torque[e.j] += e.t;
      }
}

}  // namespace wetgran::dem
