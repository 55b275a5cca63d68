// The engine: the state of a DEM run and its time step (Eq. 4-5). Its pieces, one job
// each: engineSetUp (checks and choices at start), particleOrder (wrapping, sorting),
// neighbour/ (lists, histories), wallContacts, threadRanges, forceSums (pair kernel and
// walls into the particles' sums), contactRecords (for coarse graining).
#include "dem/engine/demEngine.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "dem/engine/contactRecords.hpp"
#include "dem/engine/engineSetUp.hpp"
#include "dem/engine/forceSums.hpp"
#include "dem/engine/listFrame.hpp"
#include "dem/engine/particleOrder.hpp"
#include "dem/engine/threadRanges.hpp"
#include "dem/engine/wallContacts.hpp"
#include "dem/interaction/pairForceKernel.hpp"
#include "dem/neighbour/contactHistory.hpp"
#include "dem/neighbour/neighbourList.hpp"

namespace wetgran::dem {

struct DemEngine::Impl {
  DemEngineSettings s;
  Particles p;
  PairLaw law;
  ImageTable images;
  double dt = 0.0;
  double time = 0.0;
  std::int64_t steps = 0;
  int nThreads = 1;
  double extraRange = 0.0;  // the laws' reach beyond touching (contactLaws.hpp)
  bool withRolling = false, withTorsion = false;

  NeighbourList list;
  PairHistoryArrays hist;
  WallContactList wallList;
  std::vector<Vec3> reference;  // positions at the last rebuild
  ListFrame frame;              // where the displacement test is done (listFrame.hpp)
  std::int64_t stepsSinceRebuild = 0;
  std::int64_t stepsSinceResort = 0;
  std::size_t rebuilds = 0;

  // A rebuild's working state, shared by the threads of the step's region.
  struct Rebuild {
    bool resort = false;
    std::vector<PairHistory> records;  // across a re-sort: the id-keyed records
    std::vector<std::uint8_t> wrapCode;  // per slot
    std::unique_ptr<NeighbourSearch> search;  // during the rebuild only
    std::vector<NeighbourList> pieces;   // per thread
    NeighbourList oldList;
    PairHistoryArrays oldHist;
    WallContactList oldWalls;
  } work;

  ThreadRanges ranges;
  ForceSums sums;
  std::vector<char> moved;  // per range: moved beyond skin/2 this step
  bool recordBridgeEvents = false;
  std::vector<BridgeEvent> bridgeEvents;  // recorded since the last takeBridgeEvents()

  void setUp() {
    checkParticles(p);
    if (p.force.size() != p.size()) p.force.assign(p.size(), Vec3::Zero());
    if (p.torque.size() != p.size()) p.torque.assign(p.size(), Vec3::Zero());
    checkPlanarWalls(s.walls);
    dt = chooseEngineTimeStep(s, p);
    law = enginePairLaw(s, p, dt);
    images = ImageTable(s.periodic);
    withRolling = s.contact.rolling.stiffness > 0.0;
    withTorsion = s.contact.torsion.stiffness > 0.0;
    extraRange = extraInteractionRange(s, p);
    if (!(s.skin > 0.0)) throw std::invalid_argument("DemEngine: the neighbour skin must be > 0");
    nThreads = s.threads > 0 ? s.threads : omp_get_max_threads();
    sums = ForceSums(nThreads);
    checkPeriodic(s.periodic, p, listingCutOff(p, extraRange, s.skin));
  }

  NeighbourSearchInput searchInput() const {
    NeighbourSearchInput in;
    in.positions = &reference;
    in.radius = &p.radius;
    in.mobility = &p.mobility;
    in.periodic = s.periodic;
    in.extraRange = extraRange;
    in.skin = s.skin;
    return in;
  }

  // Builds the list from `reference` (which must equal the positions at the rebuild).
  void buildFromReference(const std::vector<PairHistory>& records) {
    list = buildNeighbourList(searchInput());
    wallList = findWallContacts(p, reference, s.walls, s.skin);
    distributeHistories(records, list, hist, wallList, p.id, images, withRolling, withTorsion);
    ranges = balancedRanges(list, wallList, p.size(), nThreads);
    ++rebuilds;
  }

  // A list rebuild by all `nt` threads of the caller's region (or by the caller alone,
  // outside one): wrap, perhaps re-sort, and the cell sort by one thread; the pair
  // search and the carrying over of the springs by rows, shared. The list and springs
  // are those of a serial rebuild, whatever the number of threads. Without a re-sort the
  // slots stay, and the springs are carried row by row (carryHistories); across a
  // re-sort they go through the id-keyed records.
  void rebuildInRegion(bool forceResort, int tid, int nt) {
    Rebuild& w = work;
#pragma omp single
    {
      w.resort = forceResort || (s.resortInterval > 0 && stepsSinceResort >= s.resortInterval);
      w.records.clear();
      if (w.resort) harvestHistories(list, hist, wallList, p.id, images, w.records);
      std::vector<std::uint64_t> ids;
      std::vector<std::uint8_t> codes;
      wrapIntoHomeCell(p, s.periodic, images, ids, codes, &w.wrapCode);
      if (w.resort) {
        rotateWrappedHistories(w.records, ids, codes, images);
        sortIntoCellOrder(p, listingCutOff(p, extraRange, s.skin));
        stepsSinceResort = 0;
      }
      reference = p.position;
      stepsSinceRebuild = 0;
      NeighbourSearchInput in = searchInput();
      // A wet list between re-sorts keeps beyond touching reach only the pairs with an
      // intact bridge (NeighbourSearchInput::previous): the same forces and bits, a
      // list about the size of the dry one. Across a re-sort the slots change, and the
      // list is built whole.
      if (!w.resort && extraRange > 0.0 && list.rowStart.size() == p.size() + 1 &&
          hist.bridge.size() == list.size()) {
        in.previous = &list;
        in.previousBridge = hist.bridge.data();
      }
      w.search = std::make_unique<NeighbourSearch>(in);
      w.pieces.resize(std::size_t(nt));
    }
    const std::size_t n = p.size();
    const std::size_t lo = n * std::size_t(tid) / std::size_t(nt), hi = n * std::size_t(tid + 1) / std::size_t(nt);
    w.search->searchRows(lo, hi, w.pieces[std::size_t(tid)]);
#pragma omp barrier
#pragma omp single
    {
      // The search's cell-ordered copies are not needed once the rows are listed (and its
      // `previous` points at the list being replaced).
      w.search.reset();
      std::swap(list, w.oldList);
      joinRows(w.pieces, list);
      std::swap(hist, w.oldHist);
      std::swap(wallList, w.oldWalls);
      wallList = findWallContacts(p, reference, s.walls, s.skin);
      if (w.resort) {
        distributeHistories(w.records, list, hist, wallList, p.id, images, withRolling, withTorsion);
      } else {
        hist.resize(list.size(), withRolling, withTorsion);
        carryWallHistories(w.oldWalls, wallList, w.wrapCode, images);
      }
      ranges = balancedRanges(list, wallList, p.size(), nThreads);
      ++rebuilds;
    }
    if (!w.resort) {
      CarryInput c;
      c.oldList = &w.oldList;
      c.oldHistories = &w.oldHist;
      c.newList = &list;
      c.id = &p.id;
      c.wrapCode = &w.wrapCode;
      c.images = &images;
      carryHistories(c, lo, hi, hist);
#pragma omp barrier
    }
  }

  void rebuild(bool forceResort) { rebuildInRegion(forceResort, 0, 1); }

  // Whether a particle of slots [lo, hi) has moved more than skin/2 since the rebuild,
  // in the frame that has moved by `m` since then.
  bool movedBeyondHalfSkin(std::size_t lo, std::size_t hi, const FrameMotion& m) const {
    const double lim = 0.25 * s.skin * s.skin;  // (skin/2)^2
    bool moved = false;
    if (!m.moves) {
      for (std::size_t i = lo; i < hi; ++i) moved |= (p.position[i] - reference[i]).squaredNorm() > lim;
    } else {
      for (std::size_t i = lo; i < hi; ++i) moved |= (p.position[i] - m.apply(reference[i])).squaredNorm() > lim;
    }
    return moved;
  }

  ForceSumsInput forceInput() {
    ForceSumsInput in;
    in.list = &list;
    in.histories = &hist;
    in.wallContacts = &wallList;
    in.walls = &s.walls;
    in.images = &images;
    in.law = &law;
    in.contact = &s.contact;
    in.ranges = &ranges;
    in.gravity = s.gravity;
    in.withRolling = withRolling;
    in.withTorsion = withTorsion;
    in.recordBridgeEvents = recordBridgeEvents && law.capillary != CapillaryLaw::none;
    return in;
  }

  void computeForces() {
    const ForceSumsInput in = forceInput();
#pragma omp parallel num_threads(nThreads)
    sums.computeInRegion(p, in, omp_get_thread_num(), omp_get_num_threads());
  }

  // One time step in one parallel region (each fork/join wakes the other threads, which
  // costs as much as a small system's whole step): kick-drift of each thread's ranges,
  // one barrier to agree whether the list must be rebuilt, the rebuild by one thread,
  // forces, then the closing kick of each range as soon as its sums are complete.
  void step() {
    const WallMotion motion = s.wallMotion;
    moved.assign(nThreads, 0);
    ++stepsSinceRebuild;
    const FrameMotion frameMotion = frame.after(stepsSinceRebuild, dt);
    const ForceSumsInput in = forceInput();  // points at the members, valid across a rebuild
#pragma omp parallel num_threads(nThreads)
    {
      const int nt = omp_get_num_threads(), tid = omp_get_thread_num();
      for (int t = tid; t < nThreads; t += nt) {
        kickDrift(p, ranges.particles[t], ranges.particles[t + 1], dt, motion);
        moved[t] = movedBeyondHalfSkin(ranges.particles[t], ranges.particles[t + 1], frameMotion);
      }
#pragma omp barrier
      // Every thread reads the same flags, so all take the same branch.
      if (std::find(moved.begin(), moved.end(), 1) != moved.end())
        rebuildInRegion(false, tid, nt);  // ends with a barrier: the new ranges are seen by all
      sums.computeInRegion(p, in, tid, nt);
      for (int t = tid; t < nThreads; t += nt) kick(p, ranges.particles[t], ranges.particles[t + 1], dt);
    }
    time += dt;
    ++steps;
    ++stepsSinceResort;
    // The forces, and the bridge states with them, are those of the positions at the new time.
    if (recordBridgeEvents) sums.takeBridgeEvents(time, bridgeEvents);
  }

  void chooseFrame() { frame = s.movingListFrame ? chooseListFrame(s.wallMotion, p, s.walls) : ListFrame(); }

  void setKinematics() {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.mobility[i] != Mobility::free)
        applyWallMotion(s.wallMotion, p.mobility[i], p.position[i], p.velocity[i], p.angularVelocity[i]);
  }
};

DemEngine::DemEngine(const DemEngineSettings& settings, Particles particles) : impl_(new Impl) {
  impl_->s = settings;
  impl_->p = std::move(particles);
  impl_->setUp();
  impl_->setKinematics();
  impl_->chooseFrame();
  impl_->ranges = singleRange(impl_->p.size(), impl_->nThreads);
  impl_->rebuild(true);
  impl_->computeForces();
}

DemEngine::DemEngine(const DemEngineSettings& settings, Particles particles,
                     const std::vector<PairHistory>& histories, const DemListState& list)
    : impl_(new Impl) {
  impl_->s = settings;
  impl_->p = std::move(particles);
  impl_->setUp();
  if (list.reference.size() != impl_->p.size())
    throw std::invalid_argument("DemEngine: the list state does not match the particles");
  impl_->chooseFrame();
  impl_->reference = list.reference;
  impl_->stepsSinceResort = list.stepsSinceResort;
  impl_->stepsSinceRebuild = list.stepsSinceRebuild;
  impl_->buildFromReference(histories);
  impl_->rebuilds = 0;
}

DemEngine::~DemEngine() = default;
DemEngine::DemEngine(DemEngine&&) noexcept = default;
DemEngine& DemEngine::operator=(DemEngine&&) noexcept = default;

void DemEngine::step() { impl_->step(); }
void DemEngine::run(std::int64_t n) {
  for (std::int64_t k = 0; k < n; ++k) impl_->step();
}

const Particles& DemEngine::particles() const { return impl_->p; }
Particles& DemEngine::mutableParticles() { return impl_->p; }

void DemEngine::setWallMotion(const WallMotion& motion) {
  impl_->s.wallMotion = motion;
  impl_->setKinematics();
  impl_->chooseFrame();
}
const WallMotion& DemEngine::wallMotion() const { return impl_->s.wallMotion; }
void DemEngine::setLidVelocity(double velocity) { impl_->s.wallMotion.lidVelocity = velocity; }

double DemEngine::timeStep() const { return impl_->dt; }
double DemEngine::time() const { return impl_->time; }
void DemEngine::setTime(double t) { impl_->time = t; }
std::int64_t DemEngine::stepCount() const { return impl_->steps; }
void DemEngine::setStepCount(std::int64_t steps) { impl_->steps = steps; }
int DemEngine::threads() const { return impl_->nThreads; }

double DemEngine::kineticEnergy() const {
  const Particles& p = impl_->p;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mobility[i] == Mobility::free)
      e += 0.5 * (p.mass[i] * p.velocity[i].squaredNorm() +
                  p.inertia[i] * p.angularVelocity[i].squaredNorm());
  return e;
}

std::size_t DemEngine::freeParticleCount() const {
  return std::size_t(std::count(impl_->p.mobility.begin(), impl_->p.mobility.end(), Mobility::free));
}
std::size_t DemEngine::rebuildCount() const { return impl_->rebuilds; }

std::size_t DemEngine::contactCount() const {
  return touchingPairCount(impl_->p, impl_->list, impl_->images);
}

std::size_t DemEngine::bridgeCount() const {
  return std::size_t(std::count(impl_->hist.bridge.begin(), impl_->hist.bridge.end(), 1));
}

std::size_t DemEngine::memoryBytes() const {
  const Impl& m = *impl_;
  const std::size_t n = m.p.size();
  const std::size_t perParticle = 8 + 1 + 3 * 8 + 6 * 24 + 24 + 1;  // arrays, reference, wrap code
  const std::size_t perPair = 4 + 4 + 1 + 24 + 1 + (m.withRolling ? 24 : 0) + (m.withTorsion ? 24 : 0);
  const auto listBytes = [&](const NeighbourList& l, const WallContactList& w) {
    return l.size() * perPair + l.rowStart.size() * sizeof(std::size_t) +
           l.rowWork.size() * sizeof(std::uint32_t) + w.size() * (4 + 2 + 24);
  };
  // The list and springs before the last rebuild are kept for the next one's carry
  // (rebuildInRegion), so the list counts twice.
  return n * perParticle + listBytes(m.list, m.wallList) + listBytes(m.work.oldList, m.work.oldWalls);
}

std::vector<PairHistory> DemEngine::histories() const {
  std::vector<PairHistory> out;
  // As listed: a checkpoint read back restores the list's springs bit for bit.
  harvestHistories(impl_->list, impl_->hist, impl_->wallList, impl_->p.id, impl_->images, out,
                   HistoryFrame::asListed);
  sortHistories(out);
  return out;
}

DemListState DemEngine::listState() const {
  DemListState s;
  s.reference = impl_->reference;
  s.stepsSinceResort = impl_->stepsSinceResort;
  s.stepsSinceRebuild = impl_->stepsSinceRebuild;
  return s;
}

void DemEngine::setBridgeEventRecording(bool on) { impl_->recordBridgeEvents = on; }
bool DemEngine::bridgeEventRecording() const { return impl_->recordBridgeEvents; }

std::vector<BridgeEvent> DemEngine::takeBridgeEvents() {
  std::vector<BridgeEvent> out;
  out.swap(impl_->bridgeEvents);
  return out;
}

const std::vector<BridgeEvent>& DemEngine::bridgeEvents() const { return impl_->bridgeEvents; }

void DemEngine::restoreBridgeEvents(std::vector<BridgeEvent> events) { impl_->bridgeEvents = std::move(events); }

std::vector<ContactRecord> DemEngine::contacts() const {
  return contactRecords(impl_->p, impl_->list, impl_->hist, impl_->images, impl_->law);
}

}  // namespace wetgran::dem
