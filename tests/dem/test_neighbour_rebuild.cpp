// The neighbour list's rebuild (dem/neighbour, dem/engine/listFrame): the search done in
// pieces by threads gives the serial list; a wet list keeps beyond touching reach only
// the pairs with a bridge, and gives the threads the same ranges; springs carried row by row between rebuilds
// equal those of the id-keyed records; and the displacement test in the frame that
// turns with the walls misses no contact while it rebuilds less often than the lab
// frame's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "dem/engine/demEngine.hpp"
#include "dem/engine/listFrame.hpp"
#include "dem/engine/particleOrder.hpp"
#include "dem/engine/threadRanges.hpp"
#include "dem/neighbour/contactHistory.hpp"
#include "dem/neighbour/neighbourList.hpp"

using namespace wetgran::dem;

namespace {

const double kR = 1e-3, kM = 8.378e-6, kJ = 0.4 * kM * kR * kR;
const double kSector = M_PI / 6.0;

void add(Particles& p, std::uint64_t id, Mobility m, const Vec3& x) {
  p.id.push_back(id);
  p.mobility.push_back(m);
  p.radius.push_back(kR);
  p.mass.push_back(kM);
  p.inertia.push_back(kJ);
  p.position.push_back(x);
  p.velocity.push_back(Vec3::Zero());
  p.angularVelocity.push_back(Vec3::Zero());
}

// Loosely packed free particles in a 30 degree sector, r in [20, 40] mm, a few of them
// just beyond either seam (to be wrapped); ids shuffled against slots.
Particles looseSector(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> r(20e-3, 40e-3), phi(-0.02, kSector + 0.02), z(1e-3, 12e-3);
  Particles p;
  std::vector<std::uint64_t> ids(n);
  for (std::size_t k = 0; k < n; ++k) ids[k] = 1000 + 7 * k;
  std::shuffle(ids.begin(), ids.end(), rng);
  for (std::size_t k = 0; k < n; ++k) {
    const double a = phi(rng), rr = r(rng);
    add(p, ids[k], Mobility::free, Vec3(rr * std::cos(a), rr * std::sin(a), z(rng)));
  }
  return p;
}

PeriodicBoundary sectorBoundary() {
  PeriodicBoundary b;
  b.kind = PeriodicKind::rotationalZ;
  b.angle = kSector;
  return b;
}

NeighbourSearchInput input(const Particles& p, const PeriodicBoundary& b) {
  NeighbourSearchInput in;
  in.positions = &p.position;
  in.radius = &p.radius;
  in.mobility = &p.mobility;
  in.periodic = b;
  in.extraRange = 0.3e-3;
  in.skin = 0.4e-3;
  return in;
}

}  // namespace

TEST(NeighbourSearch, PiecesOfRowsGiveTheSerialList) {
  const Particles p = looseSector(3000, 1);
  const NeighbourSearchInput in = input(p, sectorBoundary());
  const NeighbourList serial = buildNeighbourList(in);
  ASSERT_GT(serial.size(), 1000u);
  const NeighbourSearch search(in);
  for (std::size_t pieces : {2u, 3u, 7u}) {
    std::vector<NeighbourList> parts(pieces);
    for (std::size_t t = 0; t < pieces; ++t)
      search.searchRows(p.size() * t / pieces, p.size() * (t + 1) / pieces, parts[t]);
    NeighbourList joined;
    joinRows(parts, joined);
    EXPECT_EQ(joined.first, serial.first) << pieces << " pieces";
    EXPECT_EQ(joined.second, serial.second) << pieces << " pieces";
    EXPECT_EQ(joined.image, serial.image) << pieces << " pieces";
    EXPECT_EQ(joined.rowStart, serial.rowStart) << pieces << " pieces";
  }
}

// A wet list between re-sorts (NeighbourSearchInput::previous) keeps, of the pairs
// beyond touching reach (centre distance >= R_i + R_j + skin), exactly those with an
// intact bridge in the list it replaces, in the full list's order; its rows' work is
// the full list's, so the threads' ranges are the same, in one piece or several.
TEST(NeighbourSearch, AWetListKeepsBeyondTouchingOnlyThePairsWithABridge) {
  const Particles p = looseSector(3000, 4);
  const PeriodicBoundary b = sectorBoundary();
  const ImageTable images(b);
  const NeighbourSearchInput in = input(p, b);
  const NeighbourList full = buildNeighbourList(in);
  std::vector<std::uint8_t> bridge(full.size(), 0);
  for (std::size_t k = 0; k < full.size(); k += 3) bridge[k] = 1;
  NeighbourSearchInput wet = in;
  wet.previous = &full;
  wet.previousBridge = bridge.data();
  const NeighbourList kept = buildNeighbourList(wet);

  std::size_t next = 0, dropped = 0, keptBeyond = 0;
  for (std::size_t k = 0; k < full.size(); ++k) {
    const std::uint32_t i = full.first[k], j = full.second[k];
    const Vec3 xj = full.image[k] ? images.position(p.position[j], full.image[k]) : p.position[j];
    const double reach = p.radius[i] + p.radius[j] + in.skin;
    const bool beyond = (xj - p.position[i]).squaredNorm() >= reach * reach;
    const bool listed = next < kept.size() && kept.first[next] == i && kept.second[next] == j &&
                        kept.image[next] == full.image[k];
    EXPECT_EQ(listed, !beyond || bridge[k] != 0) << "pair " << k;
    if (listed) ++next;
    dropped += beyond && bridge[k] == 0;
    keptBeyond += beyond && bridge[k] != 0;
  }
  EXPECT_EQ(next, kept.size());
  EXPECT_GT(dropped, 100u);
  EXPECT_GT(keptBeyond, 50u);
  ASSERT_EQ(kept.rowWork.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(kept.work(i), full.rowPairs(i)) << "row " << i;
  const WallContactList noWalls;
  for (int threads : {2, 3}) {
    EXPECT_EQ(balancedRanges(kept, noWalls, p.size(), threads).particles,
              balancedRanges(full, noWalls, p.size(), threads).particles)
        << threads << " threads";
  }
  const NeighbourSearch search(wet);
  std::vector<NeighbourList> parts(3);
  for (std::size_t t = 0; t < 3; ++t) search.searchRows(p.size() * t / 3, p.size() * (t + 1) / 3, parts[t]);
  NeighbourList joined;
  joinRows(parts, joined);
  EXPECT_EQ(joined.first, kept.first);
  EXPECT_EQ(joined.second, kept.second);
  EXPECT_EQ(joined.rowStart, kept.rowStart);
  EXPECT_EQ(joined.rowWork, kept.rowWork);
}

TEST(CarryHistories, RowByRowEqualsTheRecordsThroughTheCanonicalForm) {
  Particles p = looseSector(3000, 2);
  const PeriodicBoundary b = sectorBoundary();
  const ImageTable images(b);
  const NeighbourList before = buildNeighbourList(input(p, b));
  PairHistoryArrays h;
  h.resize(before.size(), true, true);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1e-5, 1e-5);
  for (std::size_t k = 0; k < before.size(); ++k) {
    if (k % 5 == 0) continue;  // some pairs without history
    h.tangential[k] = Vec3(u(rng), u(rng), u(rng));
    h.rolling[k] = Vec3(u(rng), u(rng), u(rng));
    h.torsion[k] = Vec3(u(rng), u(rng), u(rng));
    h.bridge[k] = k % 3 == 0;
  }
  const WallContactList noWalls;
  std::vector<PairHistory> records;
  harvestHistories(before, h, noWalls, p.id, images, records);
  std::vector<std::uint64_t> ids;
  std::vector<std::uint8_t> codes, slotCodes;
  wrapIntoHomeCell(p, b, images, ids, codes, &slotCodes);
  ASSERT_GT(ids.size(), 10u) << "the test needs particles that cross the seam";
  rotateWrappedHistories(records, ids, codes, images);
  const NeighbourList after = buildNeighbourList(input(p, b));

  PairHistoryArrays viaRecords, carried;
  WallContactList w1, w2;
  distributeHistories(records, after, viaRecords, w1, p.id, images, true, true);
  carried.resize(after.size(), true, true);
  CarryInput c;
  c.oldList = &before;
  c.oldHistories = &h;
  c.newList = &after;
  c.id = &p.id;
  c.wrapCode = &slotCodes;
  c.images = &images;
  carryHistories(c, 0, p.size() / 2, carried);
  carryHistories(c, p.size() / 2, p.size(), carried);
  // Pairs seen through an image are rotated there and back by the records (Q^-1, then
  // Q): they agree to rounding; all others exactly (== on doubles: up to a zero's sign).
  std::size_t nonZero = 0, imaged = 0, differing = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < after.size(); ++k) {
    nonZero += viaRecords.bridge[k] || !viaRecords.tangential[k].isZero(0.0);
    EXPECT_EQ(viaRecords.bridge[k], carried.bridge[k]);
    const Vec3 d[3] = {viaRecords.tangential[k] - carried.tangential[k], viaRecords.rolling[k] - carried.rolling[k],
                       viaRecords.torsion[k] - carried.torsion[k]};
    const double err = std::max({d[0].norm(), d[1].norm(), d[2].norm()});
    if (after.image[k] != 0) {
      ++imaged;
      worst = std::max(worst, err);
    } else {
      differing += err != 0.0;
    }
  }
  EXPECT_GT(nonZero, after.size() / 2);
  EXPECT_GT(imaged, 20u);
  EXPECT_EQ(differing, 0u);
  EXPECT_LT(worst, 1e-15 * 1e-5 * 4) << "a few units in the last place of springs of 1e-5";
}

namespace {

// A ring of glued particles that turns at omega (the outer wall) around a static core
// (the inner wall), between two planar walls, no gravity; touching rings of free
// particles between them in a Couette flow (angular velocity rising linearly from the
// core to the ring, plus a random part), so that they collide with each other and the walls.
DemEngine stirredRing(bool movingFrame, double omega) {
  Particles p;
  std::uint64_t id = 1;
  const double rCore = 8e-3, rRing = 21e-3;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int layer = 0; layer < 4; ++layer) {
    const double z = 1e-3 + 2e-3 * layer;
    for (int k = 0; k < 66; ++k) {
      const double a = 2.0 * M_PI * (k + 0.5 * layer) / 66.0;
      add(p, id++, Mobility::rotatingWall, Vec3(rRing * std::cos(a), rRing * std::sin(a), z));
    }
    for (int k = 0; k < 25; ++k) {
      const double a = 2.0 * M_PI * k / 25.0;
      add(p, id++, Mobility::staticWall, Vec3(rCore * std::cos(a), rCore * std::sin(a), z));
    }
    for (double r = 10.2e-3; r < 19.5e-3; r += 2.2e-3) {
      const int n = int(2.0 * M_PI * r / 2.0e-3);
      for (int k = 0; k < n; ++k) {
        const double a = 2.0 * M_PI * (k + 0.3 * layer) / n;
        add(p, id++, Mobility::free, Vec3(r * std::cos(a), r * std::sin(a), z));
        const double w = omega * (r - rCore) / (rRing - rCore);
        p.velocity.back() = Vec3(-w * r * std::sin(a), w * r * std::cos(a), 0.0) +
                            0.02 * Vec3(u(rng), u(rng), u(rng));
      }
    }
  }
  DemEngineSettings s;
  s.threads = 1;
  s.gravity.setZero();
  s.contact.normal.stiffness = 100.0;
  s.contact.tangential.stiffness = 30.0;
  s.contact.tangential.friction = 0.5;
  s.movingListFrame = movingFrame;
  PlanarWall bottom, top;
  top.normal = Vec3(0, 0, -1);
  top.offset = -8e-3;
  s.walls = {bottom, top};
  DemEngine e(s, std::move(p));
  WallMotion m;
  m.angularVelocity = omega;
  e.setWallMotion(m);
  return e;
}

// Overlapping pairs (not both glued) by brute force.
std::size_t touchingPairsBruteForce(const Particles& p) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if ((p.mobility[i] == Mobility::free || p.mobility[j] == Mobility::free) &&
          (p.position[i] - p.position[j]).norm() < p.radius[i] + p.radius[j])
        ++n;
  return n;
}

}  // namespace

TEST(ListFrame, TurningWithTheWallsMissesNoContactAndRebuildsLessOften) {
  const double omega = 20.0;  // rad/s: the ring moves 0.42 m/s
  DemEngine lab = stirredRing(false, omega), turning = stirredRing(true, omega);
  std::size_t checked = 0, touching = 0;
  for (int k = 0; k < 3000; ++k) {
    lab.step();
    turning.step();
    if (k % 10 == 0) {
      const std::size_t truth = touchingPairsBruteForce(turning.particles());
      ASSERT_EQ(turning.contactCount(), truth) << "step " << k << ": a touching pair is not listed";
      touching += truth;
      ++checked;
    }
  }
  EXPECT_GT(touching, 20 * checked) << "the test needs collisions";
  EXPECT_GE(lab.rebuildCount(), 20u);
  // Omega_F = Omega r_r / (r_s + r_r) = 0.72 Omega: the ring moves 0.28 of its lab speed.
  EXPECT_LT(double(turning.rebuildCount()), 0.7 * double(lab.rebuildCount()))
      << "lab frame " << lab.rebuildCount() << " rebuilds, turning frame " << turning.rebuildCount();
  std::cout << "rebuilds in 3000 steps: lab frame " << lab.rebuildCount() << ", turning frame "
            << turning.rebuildCount() << "\n";
}

TEST(ListFrame, TheSameFrameFromTheWallsTurnedByAnyAngle) {
  // A resumed run chooses its frame from the positions at the resume: the walls have
  // turned since, and their radii changed in the last bits.
  Particles p;
  std::uint64_t id = 1;
  for (int k = 0; k < 400; ++k) {
    const double a = 0.0157 * k;
    add(p, id++, Mobility::rotatingWall, Vec3(0.110 * std::cos(a), 0.110 * std::sin(a), 1e-3));
    add(p, id++, Mobility::staticWall, Vec3(0.085 * std::cos(a), 0.085 * std::sin(a), 0.0));
  }
  WallMotion m;
  m.angularVelocity = 2.0 * M_PI * 0.01;
  const ListFrame f0 = chooseListFrame(m, p, {});
  EXPECT_NEAR(f0.angularVelocity, m.angularVelocity * 111.0 / 197.0, m.angularVelocity / 1024.0);
  for (double turn : {1e-3, 0.37, 2.9}) {
    const double c = std::cos(turn), s = std::sin(turn);
    Particles q = p;
    for (std::size_t i = 0; i < q.size(); ++i)
      if (q.mobility[i] == Mobility::rotatingWall)
        for (int step = 0; step < 50; ++step)  // as the engine turns them, step by step
          q.position[i] = Vec3(c * q.position[i].x() - s * q.position[i].y(),
                               s * q.position[i].x() + c * q.position[i].y(), q.position[i].z());
    EXPECT_EQ(chooseListFrame(m, q, {}).angularVelocity, f0.angularVelocity) << "turned by 50 x " << turn;
  }
}
