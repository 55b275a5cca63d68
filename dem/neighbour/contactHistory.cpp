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

void harvestHistories(const NeighbourList& list, const PairHistoryArrays& h,
                      const WallContactList& walls, const std::vector<std::uint64_t>& id,
                      const ImageTable& images, std::vector<PairHistory>& out,
                      HistoryFrame frame) {
  const bool roll = !h.rolling.empty(), tors = !h.torsion.empty();
  for (std::size_t k = 0; k < list.size(); ++k) {
    PairHistory r;
    r.tangentialSpring = h.tangential[k];
    if (roll) r.rollingSpring = h.rolling[k];
    if (tors) r.torsionSpring = h.torsion[k];
    r.bridgeIntact = h.bridge[k] != 0;
    if (isTrivial(r)) continue;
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
    out.push_back(r);
  }
  for (std::size_t k = 0; k < walls.size(); ++k) {
    if (walls.tangential[k].isZero(0.0)) continue;
    PairHistory r;
    r.idLow = id[walls.particle[k]];
    r.idHigh = wallHistoryId(walls.wall[k]);
    r.tangentialSpring = walls.tangential[k];
    out.push_back(r);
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
    if (it == index.end()) continue;
    PairHistory r = records[it->second];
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
    if (withRolling) h.rolling[k] = ro;
    if (withTorsion) h.torsion[k] = to;
    h.bridge[k] = r.bridgeIntact ? 1 : 0;
  }
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const auto it = index.find(Key(id[walls.particle[k]], wallHistoryId(walls.wall[k])));
    if (it != index.end()) walls.tangential[k] = records[it->second].tangentialSpring;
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
