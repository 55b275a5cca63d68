#include "dem/simulation/demSystem.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "dem/interaction/contactDuration.hpp"
#include "dem/interaction/pairForceKernel.hpp"
#include "dem/interaction/normalSpringDashpot.hpp"
#include "dem/interaction/tangentialForce.hpp"
#include "dem/neighbour/contactHistory.hpp"
#include "dem/neighbour/neighbourList.hpp"

namespace wetgran::dem {

namespace {

struct Spill {
  std::uint32_t j;
  Vec3 f;
  Vec3 t;
};

template <class T>
void permute(std::vector<T>& a, const std::vector<std::uint32_t>& perm) {
  std::vector<T> b(a.size());
  for (std::size_t k = 0; k < perm.size(); ++k) b[k] = a[perm[k]];
  a.swap(b);
}

void checkParticles(const Particles& p) {
  const std::size_t n = p.size();
  if (p.mobility.size() != n || p.radius.size() != n || p.mass.size() != n ||
      p.inertia.size() != n || p.position.size() != n || p.velocity.size() != n ||
      p.angularVelocity.size() != n)
    throw std::invalid_argument("DemSystem: particle arrays of different lengths");
  if (n >= (std::size_t(1) << 32)) throw std::invalid_argument("DemSystem: more than 2^32 particles");
  for (std::size_t i = 0; i < n; ++i)
    if (!(p.radius[i] > 0.0) || !(p.mass[i] > 0.0) || !(p.inertia[i] > 0.0)) {
      std::ostringstream m;
      m << "DemSystem: particle " << p.id[i] << " has a non-positive radius, mass or inertia";
      throw std::invalid_argument(m.str());
    }
}

}  // namespace

struct DemSystem::Impl {
  DemSettings s;
  Particles p;
  PairLaw law;
  ImageTable images;
  double dt = 0.0;
  double time = 0.0;
  std::int64_t steps = 0;
  int nThreads = 1;
  double extraRange = 0.0;
  bool withRolling = false, withTorsion = false;

  NeighbourList list;
  PairHistoryArrays hist;
  WallContactList wallList;
  std::vector<Vec3> reference;
  std::int64_t stepsSinceResort = 0;
  std::size_t rebuilds = 0;

  std::vector<std::size_t> rangeStart;      // particle ranges per thread
  std::vector<std::size_t> wallRangeStart;  // wall-contact ranges per thread
  std::vector<std::vector<Spill>> spills;
  std::vector<std::unique_ptr<PairBlockResult>> blocks;
  std::vector<char> moved;                   // per range: moved beyond skin/2 this step

  void setUp() {
    checkParticles(p);
    if (p.force.size() != p.size()) p.force.assign(p.size(), Vec3::Zero());
    if (p.torque.size() != p.size()) p.torque.assign(p.size(), Vec3::Zero());
    if (s.walls.size() > 1000) throw std::invalid_argument("DemSystem: at most 1000 planar walls");
    for (PlanarWall& w : s.walls) {
      if (!(w.normal.norm() > 0.0)) throw std::invalid_argument("DemSystem: planar wall with zero normal");
      w.normal.normalize();
    }
    // Time step from the lightest free particle (t_c of two such particles).
    double mMin = 1e300;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.mobility[i] == Mobility::free) mMin = std::min(mMin, p.mass[i]);
    if (mMin == 1e300)
      for (double m : p.mass) mMin = std::min(mMin, m);
    if (mMin == 1e300) mMin = 1.0;
    dt = chooseTimeStep(s.timeStep, s.contact.normal.stiffness, s.contact.normal.damping, mMin);
    law = makePairLaw(s.contact, s.capillary, dt);
    if (s.capillary.law == CapillaryLaw::willettFull) {
      // Monodisperse: one set of coefficients; otherwise per pair.
      const auto [rmin, rmax] = std::minmax_element(p.radius.begin(), p.radius.end());
      law.fullPerPair = p.size() > 0 && *rmin != *rmax;
      if (p.size() > 0)
        law.full = willettFullCoefficients(s.capillary.bridgeVolume, *rmin, law.contactAngleRad);
    }
    images = ImageTable(s.periodic);
    withRolling = s.contact.rolling.stiffness > 0.0;
    withTorsion = s.contact.torsion.stiffness > 0.0;
    const double rMin = p.size() ? *std::min_element(p.radius.begin(), p.radius.end()) : 1.0;
    extraRange = capillaryLawRow(s.capillary.law).reach(s.capillary, rMin);
    if (!(s.skin > 0.0)) throw std::invalid_argument("DemSystem: the neighbour skin must be > 0");
    nThreads = s.threads > 0 ? s.threads : omp_get_max_threads();
    spills.resize(nThreads);
    blocks.clear();
    for (int t = 0; t < nThreads; ++t) blocks.emplace_back(new PairBlockResult);
    checkPeriodic();
  }

  void checkPeriodic() const {
    const double rMax = p.size() ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
    const double cut = 2.0 * rMax + extraRange + s.skin;
    if (s.periodic.kind == PeriodicKind::cartesianX && !(s.periodic.length > 2.0 * cut))
      throw std::invalid_argument("DemSystem: the x period must exceed twice the interaction range");
    if (s.periodic.kind == PeriodicKind::rotationalZ) {
      if (!(s.periodic.angle > 0.0) || s.periodic.angle > M_PI)
        throw std::invalid_argument("DemSystem: a periodic sector must have 0 < angle <= 180 deg");
      // A particle must never see two images of the same partner.
      double rho = 1e300;
      for (const Vec3& x : p.position) rho = std::min(rho, std::hypot(x.x(), x.y()));
      if (!p.position.empty() && 2.0 * rho * std::sin(0.5 * s.periodic.angle) <= 2.0 * cut) {
        std::ostringstream m;
        m << "DemSystem: the sector of " << s.periodic.angle * 180.0 / M_PI
          << " deg is too narrow at radius " << rho << " m for the interaction range " << cut
          << " m (the arc must exceed twice the range)";
        throw std::invalid_argument(m.str());
      }
    }
  }

  // Brings particles back into the home cell; returns the ids and image codes used.
  void wrap(std::vector<std::uint64_t>& ids, std::vector<std::uint8_t>& codes) {
    if (s.periodic.kind == PeriodicKind::none) return;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int c = homeImage(s.periodic, p.position[i]);
      if (c == 0) continue;
      p.position[i] = images.position(p.position[i], c);
      p.velocity[i] = images.vector(p.velocity[i], c);
      p.angularVelocity[i] = images.vector(p.angularVelocity[i], c);
      ids.push_back(p.id[i]);
      codes.push_back(std::uint8_t(c));
    }
  }

  void resort() {
    const double rMax = p.size() ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
    const auto perm = cellOrder(p.position, 2.0 * rMax + extraRange + s.skin);
    permute(p.id, perm);
    permute(p.mobility, perm);
    permute(p.radius, perm);
    permute(p.mass, perm);
    permute(p.inertia, perm);
    permute(p.position, perm);
    permute(p.velocity, perm);
    permute(p.angularVelocity, perm);
    permute(p.force, perm);
    permute(p.torque, perm);
    stepsSinceResort = 0;
  }

  // Builds the list from `reference` (which must equal the positions at the rebuild).
  void buildFromReference(const std::vector<PairHistory>& records) {
    NeighbourSearchInput in;
    in.positions = &reference;
    in.radius = &p.radius;
    in.mobility = &p.mobility;
    in.periodic = s.periodic;
    in.extraRange = extraRange;
    in.skin = s.skin;
    list = buildNeighbourList(in);
    // Wall contacts: free particles within R + skin of a planar wall.
    wallList = WallContactList();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.mobility[i] != Mobility::free) continue;
      for (std::size_t w = 0; w < s.walls.size(); ++w) {
        const double d = s.walls[w].normal.dot(reference[i]) - s.walls[w].offset;
        if (d < p.radius[i] + s.skin) {
          wallList.particle.push_back(std::uint32_t(i));
          wallList.wall.push_back(std::uint16_t(w));
        }
      }
    }
    distributeHistories(records, list, hist, wallList, p.id, images, withRolling, withTorsion);
    // Thread ranges balanced by work: a pair costs about four times a particle update.
    const std::size_t n = p.size();
    rangeStart.assign(nThreads + 1, n);
    rangeStart[0] = 0;
    const double total = double(n) + 4.0 * double(list.size());
    double acc = 0.0;
    int t = 1;
    for (std::size_t i = 0; i < n && t < nThreads; ++i) {
      acc += 1.0 + 4.0 * double(list.rowStart[i + 1] - list.rowStart[i]);
      while (t < nThreads && acc >= total * t / nThreads) rangeStart[t++] = i + 1;
    }
    wallRangeStart.assign(nThreads + 1, wallList.size());
    for (int r = 0; r <= nThreads; ++r)
      wallRangeStart[r] = std::size_t(
          std::lower_bound(wallList.particle.begin(), wallList.particle.end(),
                           std::uint32_t(rangeStart[r])) - wallList.particle.begin());
    ++rebuilds;
  }

  void rebuild(bool forceResort) {
    std::vector<PairHistory> records;
    harvestHistories(list, hist, wallList, p.id, images, records);
    std::vector<std::uint64_t> ids;
    std::vector<std::uint8_t> codes;
    wrap(ids, codes);
    rotateWrappedHistories(records, ids, codes, images);
    if (forceResort || (s.resortInterval > 0 && stepsSinceResort >= s.resortInterval)) resort();
    reference = p.position;
    buildFromReference(records);
  }

  // Whether a particle of slots [lo, hi) has moved more than skin/2 since the rebuild.
  bool movedBeyondHalfSkin(std::size_t lo, std::size_t hi) const {
    const double lim = 0.25 * s.skin * s.skin;  // (skin/2)^2
    bool moved = false;
    for (std::size_t i = lo; i < hi; ++i) moved |= (p.position[i] - reference[i]).squaredNorm() > lim;
    return moved;
  }

  void wallForce(std::size_t k) {
    const std::size_t i = wallList.particle[k];
    const PlanarWall& wall = s.walls[wallList.wall[k]];
    const Vec3& n = wall.normal;
    const double d = n.dot(p.position[i]) - wall.offset;
    const double delta = p.radius[i] - d;
    if (!(delta > 0.0)) {
      wallList.tangential[k].setZero();
      return;
    }
    const double a = p.radius[i] - delta;  // contact point on the plane
    const Vec3 vr = p.velocity[i] - wall.velocity - a * p.angularVelocity[i].cross(n);
    const double vn = vr.dot(n);
    const Vec3 vt = vr - vn * n;
    const ContactParameters& c = s.contact;
    const double fn = normalSpringDashpotForce(c.normal.stiffness, c.normal.damping, delta, vn);
    Vec3& chi = wallList.tangential[k];
    Vec3 ft;
    tangentialSpringForce<SpringOnLimit::divide>(
        chi.x(), chi.y(), chi.z(), ft.x(), ft.y(), ft.z(), n.x(), n.y(), n.z(), vt.x(), vt.y(),
        vt.z(), dt, fn, c.tangential.stiffness, 0.0, c.tangential.damping, c.tangential.friction);
    p.force[i] += fn * n + ft;
    p.torque[i] += (-a * n).cross(ft);
  }

  // Forces and torques of all particles, by the calling team of threads (inside a
  // parallel region): thread tid does the ranges tid, tid + nt, ... . Ends with each
  // range's sums complete, after one barrier; the caller may go on with that range.
  void computeForcesInRegion(int tid, int nt) {
    PairKernelInput in;
    in.x = p.position.data();
    in.v = p.velocity.data();
    in.w = p.angularVelocity.data();
    in.radius = p.radius.data();
    in.first = list.first.data();
    in.second = list.second.data();
    in.image = list.image.data();
    in.images = &images;
    in.tangential = hist.tangential.data();
    in.bridge = hist.bridge.data();
    in.rolling = withRolling ? hist.rolling.data() : nullptr;
    in.torsion = withTorsion ? hist.torsion.data() : nullptr;
    const Vec3 g = s.gravity;
    for (int t = tid; t < nThreads; t += nt) {
      const std::size_t lo = rangeStart[t], hi = rangeStart[t + 1];
      for (std::size_t i = lo; i < hi; ++i) {
        p.force[i] = p.mobility[i] == Mobility::free ? Vec3(p.mass[i] * g) : Vec3::Zero();
        p.torque[i].setZero();
      }
      std::vector<Spill>& spill = spills[t];
      spill.clear();
      PairBlockResult& out = *blocks[t];
      const std::size_t kEnd = list.rowStart[hi];
      for (std::size_t k0 = list.rowStart[lo]; k0 < kEnd; k0 += kPairBlock) {
        const std::size_t k1 = std::min(kEnd, k0 + kPairBlock);
        computePairBlock(law, in, k0, k1, out);
        for (std::size_t k = k0; k < k1; ++k) {
          const std::size_t q = k - k0;
          const std::uint32_t i = list.first[k], j = list.second[k];
          const Vec3 f(out.fx[q], out.fy[q], out.fz[q]);
          p.force[i] += f;
          p.torque[i] += Vec3(out.tix[q], out.tiy[q], out.tiz[q]);
          const int c = list.image[k];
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
      for (std::size_t k = wallRangeStart[t]; k < wallRangeStart[t + 1]; ++k) wallForce(k);
    }
#pragma omp barrier
    // Merge spills into their owners' ranges, sources in thread order: deterministic.
    for (int t = tid; t < nThreads; t += nt) {
      const std::size_t lo = rangeStart[t], hi = rangeStart[t + 1];
      for (int src = 0; src < t; ++src)
        for (const Spill& e : spills[src])
          if (e.j >= lo && e.j < hi) {
            p.force[e.j] += e.f;
            p.torque[e.j] += e.t;
          }
    }
  }

  void computeForces() {
#pragma omp parallel num_threads(nThreads)
    computeForcesInRegion(omp_get_thread_num(), omp_get_num_threads());
  }

  // One time step in one parallel region (each fork/join wakes the other threads, which
  // costs as much as a small system's whole step): kick-drift of each thread's ranges,
  // one barrier to agree whether the list must be rebuilt, the rebuild by one thread,
  // forces, then the closing kick of each range as soon as its sums are complete.
  void step() {
    const WallMotion motion = s.wallMotion;
    moved.assign(nThreads, 0);
#pragma omp parallel num_threads(nThreads)
    {
      const int nt = omp_get_num_threads(), tid = omp_get_thread_num();
      for (int t = tid; t < nThreads; t += nt) {
        kickDrift(p, rangeStart[t], rangeStart[t + 1], dt, motion);
        moved[t] = movedBeyondHalfSkin(rangeStart[t], rangeStart[t + 1]);
      }
#pragma omp barrier
      // Every thread reads the same flags, so all take the same branch.
      if (std::find(moved.begin(), moved.end(), 1) != moved.end()) {
#pragma omp single
        rebuild(false);  // ends with a barrier: the new ranges are seen by all
      }
      computeForcesInRegion(tid, nt);
      for (int t = tid; t < nThreads; t += nt) kick(p, rangeStart[t], rangeStart[t + 1], dt);
    }
    time += dt;
    ++steps;
    ++stepsSinceResort;
  }

  void setKinematics() {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.mobility[i] != Mobility::free)
        applyWallMotion(s.wallMotion, p.mobility[i], p.position[i], p.velocity[i], p.angularVelocity[i]);
  }
};

DemSystem::DemSystem(const DemSettings& settings, Particles particles) : impl_(new Impl) {
  impl_->s = settings;
  impl_->p = std::move(particles);
  impl_->setUp();
  impl_->setKinematics();
  impl_->rangeStart.assign(impl_->nThreads + 1, impl_->p.size());
  impl_->rangeStart[0] = 0;
  impl_->rebuild(true);
  impl_->computeForces();
}

DemSystem::DemSystem(const DemSettings& settings, Particles particles,
                     const std::vector<PairHistory>& histories, const DemListState& list)
    : impl_(new Impl) {
  impl_->s = settings;
  impl_->p = std::move(particles);
  impl_->setUp();
  if (list.reference.size() != impl_->p.size())
    throw std::invalid_argument("DemSystem: the list state does not match the particles");
  impl_->reference = list.reference;
  impl_->stepsSinceResort = list.stepsSinceResort;
  impl_->buildFromReference(histories);
  impl_->rebuilds = 0;
}

DemSystem::~DemSystem() = default;
DemSystem::DemSystem(DemSystem&&) noexcept = default;
DemSystem& DemSystem::operator=(DemSystem&&) noexcept = default;

void DemSystem::step() { impl_->step(); }
void DemSystem::run(std::int64_t n) {
  for (std::int64_t k = 0; k < n; ++k) impl_->step();
}

const Particles& DemSystem::particles() const { return impl_->p; }
Particles& DemSystem::mutableParticles() { return impl_->p; }

void DemSystem::refreshForces() {
  impl_->setKinematics();
  impl_->rebuild(false);
  impl_->computeForces();
}

void DemSystem::setWallMotion(const WallMotion& motion) {
  impl_->s.wallMotion = motion;
  impl_->setKinematics();
}
const WallMotion& DemSystem::wallMotion() const { return impl_->s.wallMotion; }
void DemSystem::setWallVelocity(std::size_t wall, const Vec3& velocity) {
  impl_->s.walls.at(wall).velocity = velocity;
}

double DemSystem::timeStep() const { return impl_->dt; }
double DemSystem::time() const { return impl_->time; }
void DemSystem::setTime(double t) { impl_->time = t; }
std::int64_t DemSystem::stepCount() const { return impl_->steps; }
void DemSystem::setStepCount(std::int64_t steps) { impl_->steps = steps; }
int DemSystem::threads() const { return impl_->nThreads; }

double DemSystem::kineticEnergy() const {
  const Particles& p = impl_->p;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mobility[i] == Mobility::free)
      e += 0.5 * (p.mass[i] * p.velocity[i].squaredNorm() +
                  p.inertia[i] * p.angularVelocity[i].squaredNorm());
  return e;
}

std::size_t DemSystem::freeParticleCount() const {
  return std::size_t(std::count(impl_->p.mobility.begin(), impl_->p.mobility.end(), Mobility::free));
}
std::size_t DemSystem::pairCount() const { return impl_->list.size(); }
std::size_t DemSystem::rebuildCount() const { return impl_->rebuilds; }

std::size_t DemSystem::contactCount() const {
  const Impl& m = *impl_;
  std::size_t c = 0;
  for (std::size_t k = 0; k < m.list.size(); ++k) {
    const std::uint32_t i = m.list.first[k], j = m.list.second[k];
    const Vec3 d = m.p.position[i] - m.images.position(m.p.position[j], m.list.image[k]);
    const double r = m.p.radius[i] + m.p.radius[j];
    if (d.squaredNorm() < r * r) ++c;
  }
  return c;
}

std::size_t DemSystem::bridgeCount() const {
  return std::size_t(std::count(impl_->hist.bridge.begin(), impl_->hist.bridge.end(), 1));
}

std::size_t DemSystem::memoryBytes() const {
  const Impl& m = *impl_;
  const std::size_t n = m.p.size(), np = m.list.size();
  const std::size_t perParticle = 8 + 1 + 3 * 8 + 6 * 24 + 24;  // arrays + reference
  const std::size_t perPair = 4 + 4 + 1 + 24 + 1 + (m.withRolling ? 24 : 0) + (m.withTorsion ? 24 : 0);
  return n * perParticle + np * perPair + (n + 1) * sizeof(std::size_t) +
         m.wallList.size() * (4 + 2 + 24);
}

std::vector<PairHistory> DemSystem::histories() const {
  std::vector<PairHistory> out;
  harvestHistories(impl_->list, impl_->hist, impl_->wallList, impl_->p.id, impl_->images, out);
  sortHistories(out);
  return out;
}

DemListState DemSystem::listState() const {
  DemListState s;
  s.reference = impl_->reference;
  s.stepsSinceResort = impl_->stepsSinceResort;
  return s;
}

std::vector<ContactRecord> DemSystem::contacts() const {
  const Impl& m = *impl_;
  const Particles& p = m.p;
  const PairLaw& law = m.law;
  std::vector<ContactRecord> out;
  for (std::size_t k = 0; k < m.list.size(); ++k) {
    const std::uint32_t i = m.list.first[k], j = m.list.second[k];
    const int c = m.list.image[k];
    const Vec3 d = p.position[i] - m.images.position(p.position[j], c);
    const double r = d.norm();
    const Vec3 n = d / r;
    const double delta = p.radius[i] + p.radius[j] - r;
    const bool bridge = m.law.capillary != CapillaryLaw::none && m.hist.bridge[k] != 0;
    if (!(delta > 0.0) && !bridge) continue;
    const double ai = p.radius[i] - 0.5 * delta, aj = p.radius[j] - 0.5 * delta;
    ContactRecord rec;
    rec.i = i;
    rec.j = j;
    rec.overlap = delta;
    Vec3 f = Vec3::Zero();
    if (delta > 0.0) {
      const Vec3 vj = m.images.vector(p.velocity[j], c), wj = m.images.vector(p.angularVelocity[j], c);
      const Vec3 vr = p.velocity[i] - vj - (ai * p.angularVelocity[i] + aj * wj).cross(n);
      const double vn = vr.dot(n);
      const Vec3 vt = vr - vn * n;
      const double fn = normalSpringDashpotForce(law.kn, law.gn, delta, vn);  // Eq. 8
      // Eq. 9-10 with the spring as the step left it (consistent with the limit).
      const Vec3& chi = m.hist.tangential[k];
      Vec3 ft(tangentialSpringDashpot(law.kt, chi.x(), law.gt, vt.x()),
              tangentialSpringDashpot(law.kt, chi.y(), law.gt, vt.y()),
              tangentialSpringDashpot(law.kt, chi.z(), law.gt, vt.z()));
      ft *= coulombScale(ft.x() * ft.x() + ft.y() * ft.y() + ft.z() * ft.z(), coulombLimit(law.mu, fn));
      f = fn * n + ft;
    }
    Vec3 fc = Vec3::Zero();
    if (bridge) fc = -capillaryForce(law, -delta, bridgeRadius(p.radius[i], p.radius[j])) * n;
    rec.force = f + fc;
    rec.capillaryForce = fc;
    rec.branchI = -ai * n;
    rec.branchJ = m.images.vectorInverse(Vec3(aj * n), c);
    out.push_back(rec);
  }
  return out;
}

}  // namespace wetgran::dem
