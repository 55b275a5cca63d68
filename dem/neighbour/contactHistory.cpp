#include "dem/neighbour/contactHistory.hpp"

#include <algorithm>
#include <unordered_map>

namespace wetgran::dem {

namespace {
struct KeyHash {
  std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& k) const {
    std::uint64_t h = k.first * 0x9E3779B97F4A7C15ull ^ (k.second + 0x632BE59BD9B4E019ull);
    h ^= h >> 29;
    return std::size_t(h * 0xBF58476D1CE4E5B9ull);
  }
};
using Key = std::pair<std::uint64_t, std::uint64_t>;
}  // namespace

void PairHistoryArrays::resize(std::size_t n, bool withRolling, bool withTorsion) {
  tangential.assign(n, Vec3::Zero());
  rolling.assign(withRolling ? n : 0, Vec3::Zero());
  torsion.assign(withTorsion ? n : 0, Vec3::Zero());
  bridge.assign(n, 0);
}

bool isTrivial(const PairHistory& h) {
  return !h.bridgeIntact && h.tangentialSpring.isZero(0.0) && h.rollingSpring.isZero(0.0) &&
         h.torsionSpring.isZero(0.0);
}

void sortHistories(std::vector<PairHistory>& records) {
  std::sort(records.begin(), records.end(), [](const PairHistory& a, const PairHistory& b) {
    return a.idLow != b.idLow ? a.idLow < b.idLow : a.idHigh < b.idHigh;
  });
}

namespace {
// Springs of idHigh in idHigh's frame, idLow seen through image c -> idLow's springs in
// idLow's own frame: that frame rotated back through the image. Seen from the other
// particle (n -> -n, omega_i - omega_j -> omega_j - omega_i) the tangential (Eq. 9)
// and torsion springs change sign, the rolling one does not: its velocity
// -R_eff (omega_i - omega_j) x n is the same from both sides (rollingResistance.hpp).
void intoLowFrame(PairHistory& r, int c, const ImageTable& images) {
  r.tangentialSpring = -images.vectorInverse(r.tangentialSpring, c);
  r.rollingSpring = images.vectorInverse(r.rollingSpring, c);
  r.torsionSpring = -images.vectorInverse(r.torsionSpring, c);
  r.storedImage = 0;
}
}  // namespace

void canonicalize(PairHistory& r, const ImageTable& images) {
  if (r.storedImage != 0) intoLowFrame(r, r.storedImage, images);
}

bool harvestPair(const NeighbourList& list, const PairHistoryArrays& h, std::size_t k,
                 const std::vector<std::uint64_t>& id, const ImageTable& images,
                 HistoryFrame frame, PairHistory& r) {
  r = PairHistory();
  r.tangentialSpring = h.tangential[k];
  if (!h.rolling.empty()) r.rollingSpring = h.rolling[k];
  if (!h.torsion.empty()) r.torsionSpring = h.torsion[k];
  r.bridgeIntact = h.bridge[k] != 0;
  if (isTrivial(r)) return false;
  const std::uint64_t a = id[list.first[k]], b = id[list.second[k]];
  if (a < b) {
    r.idLow = a;
    r.idHigh = b;
  } else {
    r.idLow = b;
    r.idHigh = a;
    const int c = list.image[k];
    if (frame == HistoryFrame::canonical || c == 0) intoLowFrame(r, c, images);
    else r.storedImage = static_cast<std::uint8_t>(c);
  }
  return true;
}

void placePair(PairHistory r, const NeighbourList& list, std::size_t k,
               const std::vector<std::uint64_t>& id, const ImageTable& images,
               PairHistoryArrays& h) {
  const std::uint64_t a = id[list.first[k]], b = id[list.second[k]];
  const bool sameFrame = r.storedImage != 0 && a > b && r.storedImage == list.image[k];
  if (!sameFrame) canonicalize(r, images);
  Vec3 t = r.tangentialSpring, ro = r.rollingSpring, to = r.torsionSpring;
  if (a > b && !sameFrame) {
    const int c = list.image[k];
    t = -images.vector(t, c);
    ro = images.vector(ro, c);  // no sign change: see intoLowFrame
    to = -images.vector(to, c);
  }
  h.tangential[k] = t;
  if (!h.rolling.empty()) h.rolling[k] = ro;
  if (!h.torsion.empty()) h.torsion[k] = to;
  h.bridge[k] = r.bridgeIntact ? 1 : 0;
}

void harvestHistories(const NeighbourList& list, const PairHistoryArrays& h,
                      const WallContactList& walls, const std::vector<std::uint64_t>& id,
                      const ImageTable& images, std::vector<PairHistory>& out,
                      HistoryFrame frame) {
  PairHistory r;
  for (std::size_t k = 0; k < list.size(); ++k)
    if (harvestPair(list, h, k, id, images, frame, r)) out.push_back(r);
  for (std::size_t k = 0; k < walls.size(); ++k) {
    if (walls.tangential[k].isZero(0.0)) continue;
    PairHistory w;
    w.idLow = id[walls.particle[k]];
    w.idHigh = wallHistoryId(walls.wall[k]);
    w.tangentialSpring = walls.tangential[k];
    out.push_back(w);
  }
}

void distributeHistories(const std::vector<PairHistory>& records, const NeighbourList& list,
                         PairHistoryArrays& h, WallContactList& walls,
                         const std::vector<std::uint64_t>& id, const ImageTable& images,
                         bool withRolling, bool withTorsion) {
  h.resize(list.size(), withRolling, withTorsion);
  walls.tangential.assign(walls.size(), Vec3::Zero());
  if (records.empty()) return;
  std::unordered_map<Key, std::size_t, KeyHash> index;
  index.reserve(records.size() * 2);
  for (std::size_t r = 0; r < records.size(); ++r)
    index.emplace(Key(records[r].idLow, records[r].idHigh), r);
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::uint64_t a = id[list.first[k]], b = id[list.second[k]];
    const auto it = index.find(a < b ? Key(a, b) : Key(b, a));
    if (it != index.end()) placePair(records[it->second], list, k, id, images, h);
  }
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const auto it = index.find(Key(id[walls.particle[k]], wallHistoryId(walls.wall[k])));
    if (it != index.end()) walls.tangential[k] = records[it->second].tangentialSpring;
  }
}

void carryHistories(const CarryInput& in, std::size_t rowLo, std::size_t rowHi,
                    PairHistoryArrays& h) {
  const NeighbourList& from = *in.oldList;
  const NeighbourList& to = *in.newList;
  const PairHistoryArrays& old = *in.oldHistories;
  const std::vector<std::uint64_t>& id = *in.id;
  const std::vector<std::uint8_t>& wrapped = *in.wrapCode;
  const ImageTable& images = *in.images;
  const bool roll = !h.rolling.empty(), tors = !h.torsion.empty();
  PairHistory r;
  for (std::size_t i = rowLo; i < rowHi; ++i) {
    const std::size_t o0 = from.rowStart[i], o1 = from.rowStart[i + 1];
    for (std::size_t k = to.rowStart[i]; k < to.rowStart[i + 1]; ++k) {
      const std::uint32_t j = to.second[k];
      if (!wrapped[i] && !wrapped[j]) {
        // Neither moved through a seam: the pair is listed as before, springs as they are.
        for (std::size_t o = o0; o < o1; ++o)
          if (from.second[o] == j && from.image[o] == to.image[k]) {
            h.tangential[k] = old.tangential[o];
            if (roll) h.rolling[k] = old.rolling[o];
            if (tors) h.torsion[k] = old.torsion[o];
            h.bridge[k] = old.bridge[o];
            break;
          }
        continue;
      }
      // One of them was wrapped: through the canonical form, as harvest, rotate, distribute.
      for (std::size_t o = o0; o < o1; ++o) {
        if (from.second[o] != j) continue;
        if (harvestPair(from, old, o, id, images, HistoryFrame::canonical, r)) {
          const int c = wrapped[id[i] < id[j] ? i : j];
          if (c != 0) {
            r.tangentialSpring = images.vector(r.tangentialSpring, c);
            r.rollingSpring = images.vector(r.rollingSpring, c);
            r.torsionSpring = images.vector(r.torsionSpring, c);
          }
          placePair(r, to, k, id, images, h);
        }
        break;
      }
    }
  }
}

void carryWallHistories(const WallContactList& from, WallContactList& to,
                        const std::vector<std::uint8_t>& wrapCode, const ImageTable& images) {
  to.tangential.assign(to.size(), Vec3::Zero());
  // Both lists are ordered by particle slot, then wall: a merge.
  std::size_t o = 0;
  for (std::size_t k = 0; k < to.size(); ++k) {
    const auto key = [](const WallContactList& l, std::size_t m) {
      return (std::uint64_t(l.particle[m]) << 16) | l.wall[m];
    };
    while (o < from.size() && key(from, o) < key(to, k)) ++o;
    if (o == from.size() || key(from, o) != key(to, k)) continue;
    const int c = wrapCode[to.particle[k]];
    to.tangential[k] = c ? images.vector(from.tangential[o], c) : from.tangential[o];
  }
}

void rotateWrappedHistories(std::vector<PairHistory>& records,
                            const std::vector<std::uint64_t>& wrappedIds,
                            const std::vector<std::uint8_t>& wrappedCodes,
                            const ImageTable& images) {
  if (wrappedIds.empty()) return;
  std::unordered_map<std::uint64_t, std::uint8_t> code;
  code.reserve(wrappedIds.size() * 2);
  for (std::size_t k = 0; k < wrappedIds.size(); ++k) code.emplace(wrappedIds[k], wrappedCodes[k]);
  for (PairHistory& r : records) {
    const auto it = code.find(r.idLow);
    if (it == code.end()) continue;
    canonicalize(r, images);
    r.tangentialSpring = images.vector(r.tangentialSpring, it->second);
    r.rollingSpring = images.vector(r.rollingSpring, it->second);
    r.torsionSpring = images.vector(r.torsionSpring, it->second);
  }
}

}  // namespace wetgran::dem
