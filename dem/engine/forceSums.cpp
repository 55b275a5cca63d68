#include "dem/engine/forceSums.hpp"

#include <algorithm>

#include "dem/engine/wallContacts.hpp"

namespace wetgran::dem {

ForceSums::ForceSums(int threads) : threads_(threads), spills_(threads), events_(threads) {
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
  RowSums row;
  for (std::size_t k0 = list.rowStart[lo]; k0 < kEnd; k0 += kPairBlock) {
    const std::size_t k1 = std::min(kEnd, k0 + kPairBlock);
    // The bridge states before the block, to see which ones it changed: read only, the
    // kernel and the trajectory stay as they are.
    std::uint8_t before[kPairBlock];
    if (in.recordBridgeEvents) std::copy(k.bridge + k0, k.bridge + k1, before);
    computePairBlock(*in.law, k, k0, k1, out);
    if (in.recordBridgeEvents) noteBridgeChanges(p, in, k0, k1, before, t);
    scatterBlock(p, list, images, out, k0, k1, hi, row, spill);
  }
  row.flush(p);
  for (std::size_t w = in.ranges->walls[t]; w < in.ranges->walls[t + 1]; ++w)
    addWallForce(p, *in.wallContacts, w, *in.walls, *in.contact, in.law->dt);
}

// The block's results into the particles' sums. The row's particle i keeps its sums in
// locals from its first pair to its last (rows are contiguous in the list; a row may
// span blocks, so they carry over in `row`): the same additions in the same order as
// adding into force[i] pair by pair, so the same bits, without a store and a reload of
// force[i] per pair (j is never i: the list pairs no particle with its own image,
// NeighbourSearch::searchRows). Raw pointers: the compiler need not reload the vectors'
// data after every store.
void ForceSums::scatterBlock(Particles& p, const NeighbourList& list, const ImageTable& images,
                             const PairBlockResult& out, std::size_t k0, std::size_t k1,
                             std::size_t hi, RowSums& row, std::vector<Spill>& spill) {
  const std::uint32_t* __restrict first = list.first.data();
  const std::uint32_t* __restrict second = list.second.data();
  const std::uint8_t* __restrict image = list.image.data();
  double* __restrict force = p.force.data()->data();
  double* __restrict torque = p.torque.data()->data();
  std::uint32_t i = row.particle;
  double fx = row.f[0], fy = row.f[1], fz = row.f[2], tx = row.t[0], ty = row.t[1], tz = row.t[2];
  for (std::size_t q = 0; q < k1 - k0; ++q) {
    const std::size_t pair = k0 + q;
    const std::uint32_t pi = first[pair], j = second[pair];
    if (pi != i) {
      if (i != RowSums::none) {
        force[3 * i] = fx, force[3 * i + 1] = fy, force[3 * i + 2] = fz;
        torque[3 * i] = tx, torque[3 * i + 1] = ty, torque[3 * i + 2] = tz;
      }
      i = pi;
      fx = force[3 * i], fy = force[3 * i + 1], fz = force[3 * i + 2];
      tx = torque[3 * i], ty = torque[3 * i + 1], tz = torque[3 * i + 2];
    }
    const Vec3 f(out.fx[q], out.fy[q], out.fz[q]);
    fx += f.x(), fy += f.y(), fz += f.z();
    tx += out.tix[q], ty += out.tiy[q], tz += out.tiz[q];
    const int c = image[pair];
    const Vec3 fj = c ? Vec3(-images.vectorInverse(f, c)) : Vec3(-f);
    const Vec3 tj(out.tjx[q], out.tjy[q], out.tjz[q]);
    const Vec3 tjh = c ? images.vectorInverse(tj, c) : tj;
    if (j < hi) {
      force[3 * j] += fj.x(), force[3 * j + 1] += fj.y(), force[3 * j + 2] += fj.z();
      torque[3 * j] += tjh.x(), torque[3 * j + 1] += tjh.y(), torque[3 * j + 2] += tjh.z();
    } else {
      spill.push_back({j, fj, tjh});
    }
  }
  row.particle = i;
  row.f = Vec3(fx, fy, fz);
  row.t = Vec3(tx, ty, tz);
}

void ForceSums::RowSums::flush(Particles& p) const {
  if (particle == none) return;
  p.force[particle] = f;
  p.torque[particle] = t;
}

// A bridge that was not there and is (it formed at contact) or was there and is not (it
// ruptured beyond s_crit, Eq. 12), at the midpoint of the two centres, j seen through its
// periodic image (i's frame: r and z, all that coarse graining uses, are those of the
// pair wherever the seam lies).
void ForceSums::noteBridgeChanges(const Particles& p, const ForceSumsInput& in, std::size_t k0,
                                  std::size_t k1, const std::uint8_t* before, int t) {
  const NeighbourList& list = *in.list;
  const std::uint8_t* after = in.histories->bridge.data();
  for (std::size_t k = k0; k < k1; ++k) {
    if (after[k] == before[k - k0]) continue;
    BridgeEvent e;
    const Vec3 xj = in.images->position(p.position[list.second[k]], list.image[k]);
    e.centre = 0.5 * (p.position[list.first[k]] + xj);
    e.kind = after[k] != 0 ? BridgeEventKind::formed : BridgeEventKind::ruptured;
    events_[t].push_back(e);
  }
}

void ForceSums::takeBridgeEvents(double time, std::vector<BridgeEvent>& out) {
  for (std::vector<BridgeEvent>& thread : events_) {
    for (BridgeEvent& e : thread) {
      e.time = time;
      out.push_back(e);
    }
    thread.clear();
  }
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
