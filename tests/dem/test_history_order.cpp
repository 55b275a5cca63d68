// The stored order of a pair does not change its physics (issue 10, item 2): the
// history of a pair listed as (A, B), carried through the canonical records into a
// list that holds it as (B, A) (a re-sort), gives the same torques on A and B.
// Under the swap n -> -n and omega_i - omega_j -> omega_j - omega_i, so the rolling
// velocity -R_eff (omega_i - omega_j) x n keeps its sign (and so must the rolling
// spring), while the torsion velocity R_eff ((omega_i - omega_j).n) n changes sign.
#include <gtest/gtest.h>

#include "dem/interaction/rollingResistance.hpp"
#include "dem/interaction/torsionResistance.hpp"
#include "dem/neighbour/contactHistory.hpp"

using namespace wetgran::dem;

namespace {

constexpr double kR = 1e-3, kReff = 0.5e-3, kDt = 1e-5, kFn = 1e-3, kK = 10.0, kMu = 0.5;

NeighbourList onePair(std::uint32_t first, std::uint32_t second, std::uint8_t image) {
  NeighbourList list;
  list.first = {first};
  list.second = {second};
  list.image = {image};
  list.rowStart = {0, 1, 1};
  return list;
}

// Springs of the pair held as (first = slot 0, second = slot 1) moved into a list that
// holds it as (slot 1, slot 0); ids 1 (slot 0) and 2 (slot 1) or the other way round.
PairHistoryArrays reordered(const PairHistoryArrays& h, const std::vector<std::uint64_t>& id) {
  const ImageTable images;
  std::vector<PairHistory> records;
  harvestHistories(onePair(0, 1, 0), h, WallContactList{}, id, images, records);
  PairHistoryArrays out;
  WallContactList walls;
  distributeHistories(records, onePair(1, 0, 0), out, walls, id, images, true, true);
  return out;
}

void expectTorquesIndependentOfOrder(const std::vector<std::uint64_t>& id) {
  const Vec3 xA(0.0, 0.0, 0.0), xB(2 * kR - 1e-5, 0.3e-3, 0.1e-3);
  const Vec3 wA(3.0, -1.0, 2.0), wB(-0.5, 2.5, 1.0);
  const Vec3 n = (xA - xB).normalized();  // order (A, B): n from B to A
  PairHistoryArrays h;
  h.resize(1, true, true);
  for (int k = 0; k < 5; ++k) {  // build the springs up in order (A, B)
    rollingTorque(h.rolling[0], n, wA - wB, kReff, kDt, kFn, kK, kMu);
    torsionTorque(h.torsion[0], n, wA - wB, kReff, kDt, kFn, kK, kMu);
  }
  PairHistoryArrays swapped = reordered(h, id);

  // One more step in each order; the kernel gives the first particle t, the second -t.
  Vec3 rollingAB = h.rolling[0], torsionAB = h.torsion[0];
  const Vec3 rollOnA = rollingTorque(rollingAB, n, wA - wB, kReff, kDt, kFn, kK, kMu);
  const Vec3 twistOnA = torsionTorque(torsionAB, n, wA - wB, kReff, kDt, kFn, kK, kMu);
  const Vec3 rollOnB = rollingTorque(swapped.rolling[0], -n, wB - wA, kReff, kDt, kFn, kK, kMu);
  const Vec3 twistOnB = torsionTorque(swapped.torsion[0], -n, wB - wA, kReff, kDt, kFn, kK, kMu);
  ASSERT_GT(rollOnA.norm(), 0.0);
  ASSERT_GT(twistOnA.norm(), 0.0);
  EXPECT_LT((rollOnA + rollOnB).norm(), 1e-12 * rollOnA.norm())
      << "rolling torque on A: " << rollOnA.transpose() << " in order (A, B), "
      << (-rollOnB).transpose() << " in order (B, A)";
  EXPECT_LT((twistOnA + twistOnB).norm(), 1e-12 * twistOnA.norm())
      << "torsion torque on A: " << twistOnA.transpose() << " in order (A, B), "
      << (-twistOnB).transpose() << " in order (B, A)";
}

}  // namespace

TEST(HistoryOrder, TorquesDoNotDependOnTheStoredOrderLowIdFirst) {
  expectTorquesIndependentOfOrder({1, 2});  // A has the lower id: stored, then converted
}

TEST(HistoryOrder, TorquesDoNotDependOnTheStoredOrderHighIdFirst) {
  expectTorquesIndependentOfOrder({2, 1});  // A has the higher id: converted, then stored
}
