// The split-bottom protocol on top of DemSystem: build the cell, fill, settle, shear.
#include "dem/simulation/simulation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dem/geometry/splitBottomCell.hpp"
#include "dem/simulation/demSystem.hpp"

namespace wetgran::dem {

namespace {

constexpr double kGravity = 9.81;
constexpr double kPacking = 0.62;       // random packing of nearly frictionless spheres
constexpr int kSettleCheckInterval = 100;  // steps between kinetic-energy checks

void checkCell(const RunConfig& c) {
  const CellGeometry& g = c.cell;
  std::ostringstream m;
  if (!(g.innerRadius > 0.0 && g.innerRadius < g.splitRadius && g.splitRadius < g.outerRadius))
    m << "cell: need 0 < inner_radius < split_radius < outer_radius (got " << g.innerRadius << ", "
      << g.splitRadius << ", " << g.outerRadius << " m)";
  else if (!(g.fillHeight > 2.0 * c.material.diameter))
    m << "cell: fill_height " << g.fillHeight << " m must exceed two particle diameters";
  else if (!(g.sectorAngle.degrees() > 0.0 && g.sectorAngle.degrees() <= 360.0))
    m << "cell: sector_angle " << g.sectorAngle.degrees() << " deg must be in (0, 360]";
  else if (g.sectorAngle.degrees() < 360.0 && g.sectorAngle.degrees() > 180.0)
    m << "cell: a periodic sector must be at most 180 deg (or 360 for the full ring), got "
      << g.sectorAngle.degrees();
  if (!m.str().empty()) throw std::invalid_argument(m.str());
}

DemSettings settingsFor(const RunConfig& c) {
  DemSettings s;
  s.contact = c.material.contact;
  s.capillary = c.material.capillary;
  s.gravity = Vec3(0.0, 0.0, -kGravity);
  s.timeStep = c.protocol.timeStep;
  s.skin = c.protocol.neighbourSkin;
  s.resortInterval = c.protocol.resortInterval;
  s.threads = c.threads;
  if (c.cell.sectorAngle.degrees() < 360.0) {
    s.periodic.kind = PeriodicKind::rotationalZ;
    s.periodic.angle = sectorAngle(c.cell);
  }
  // A flat backstop under the glued bottom layer (centres at z = 0); free particles
  // never reach it through the rough layer, it only guards against leaks.
  s.walls.push_back(PlanarWall{Vec3::UnitZ(), -0.5 * c.material.diameter, Vec3::Zero()});
  s.wallMotion.kind = WallMotion::Kind::rotationAboutZ;
  s.wallMotion.angularVelocity = 0.0;
  return s;
}

// Builds the particles of a fresh run; returns the top of the fill (for its duration).
Particles buildCell(const RunConfig& c, double& fillTop) {
  Particles p;
  std::uint64_t nextId = 0;
  const std::size_t n = fillParticleCount(c.cell, c.material, kPacking);
  if (n == 0) throw std::invalid_argument("cell: no particles fit into the cell");
  // Fill first (ids 0..n-1 are the free particles), then the walls up to the fill top.
  fillTop = addFillParticles(c.cell, c.material, c.protocol, n, p, nextId);
  addRoughWalls(c.cell, c.material, fillTop + c.material.diameter, p, nextId);
  return p;
}

}  // namespace

struct Simulation::Impl {
  RunConfig config;
  std::unique_ptr<DemSystem> dem;
  Phase phase = Phase::fill;
  double phaseStart = 0.0;
  double wallAngle = 0.0;
  double fillDuration = 0.0;
  std::size_t freeCount = 0;

  double omega() const { return 2.0 * M_PI * config.cell.rotationFrequency; }

  void enter(Phase next) {
    phase = next;
    phaseStart = dem->time();
    WallMotion m = dem->wallMotion();
    m.angularVelocity = next == Phase::shear ? omega() : 0.0;
    dem->setWallMotion(m);
  }

  // Phase change after the step just taken; true if the phase changed.
  bool checkPhase() {
    const double t = dem->time() - phaseStart;
    const double halfStep = 0.5 * dem->timeStep();
    switch (phase) {
      case Phase::fill:
        if (t >= fillDuration - halfStep) {
          enter(Phase::settle);
          return true;
        }
        return false;
      case Phase::settle: {
        if (t >= config.protocol.maxSettleTime - halfStep) {
          enter(Phase::shear);
          return true;
        }
        if (dem->stepCount() % kSettleCheckInterval != 0) return false;
        const double ke = dem->kineticEnergy() / double(freeCount ? freeCount : 1);
        if (ke < config.protocol.settleKineticEnergyPerParticle) {
          enter(Phase::shear);
          return true;
        }
        return false;
      }
      case Phase::shear:
        if (t >= config.protocol.shearDuration - halfStep) {
          phase = Phase::done;
          phaseStart = dem->time();
          return true;
        }
        return false;
      default:
        return false;
    }
  }
};

Simulation::Simulation(const RunConfig& config) : impl_(new Impl) {
  checkCell(config);
  impl_->config = config;
  double fillTop = 0.0;
  Particles p = buildCell(config, fillTop);
  impl_->fillDuration = std::sqrt(2.0 * fillTop / kGravity);
  impl_->dem.reset(new DemSystem(settingsFor(config), std::move(p)));
  impl_->freeCount = impl_->dem->freeParticleCount();
}

Simulation::Simulation(const RunConfig& config, const SimulationState& state) : impl_(new Impl) {
  checkCell(config);
  impl_->config = config;
  double fillTop = 0.0;
  buildCell(config, fillTop);  // only for the fill duration, which the state does not hold
  impl_->fillDuration = std::sqrt(2.0 * fillTop / kGravity);
  DemSettings s = settingsFor(config);
  s.wallMotion.angularVelocity = state.phase == Phase::shear ? impl_->omega() : 0.0;
  DemListState list;
  list.reference = state.neighbourReference;
  list.stepsSinceResort = state.stepsSinceResort;
  impl_->dem.reset(new DemSystem(s, state.particles, state.histories, list));
  impl_->dem->setTime(state.time);
  impl_->dem->setStepCount(state.step);
  impl_->phase = state.phase;
  impl_->phaseStart = state.phaseStartTime;
  impl_->wallAngle = state.wallAngle;
  impl_->freeCount = impl_->dem->freeParticleCount();
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

std::int64_t Simulation::advance(std::int64_t steps) {
  std::int64_t taken = 0;
  Impl& m = *impl_;
  while (taken < steps && m.phase != Phase::done) {
    m.dem->step();
    if (m.phase == Phase::shear) m.wallAngle += m.omega() * m.dem->timeStep();
    ++taken;
    if (m.checkPhase()) break;
  }
  return taken;
}

Phase Simulation::phase() const { return impl_->phase; }
std::int64_t Simulation::step() const { return impl_->dem->stepCount(); }
double Simulation::time() const { return impl_->dem->time(); }
double Simulation::phaseTime() const { return impl_->dem->time() - impl_->phaseStart; }
double Simulation::timeStep() const { return impl_->dem->timeStep(); }
double Simulation::kineticEnergy() const { return impl_->dem->kineticEnergy(); }
std::size_t Simulation::particleCount() const { return impl_->dem->particles().size(); }
std::size_t Simulation::freeParticleCount() const { return impl_->freeCount; }
const RunConfig& Simulation::config() const { return impl_->config; }

SimulationState Simulation::captureState() const {
  SimulationState s;
  s.particles = impl_->dem->particles();
  s.histories = impl_->dem->histories();
  s.phase = impl_->phase;
  s.step = impl_->dem->stepCount();
  s.time = impl_->dem->time();
  s.phaseStartTime = impl_->phaseStart;
  s.wallAngle = impl_->wallAngle;
  const DemListState list = impl_->dem->listState();
  s.neighbourReference = list.reference;
  s.stepsSinceResort = list.stepsSinceResort;
  return s;
}

Snapshot Simulation::snapshot() const {
  const Impl& m = *impl_;
  const Particles& p = m.dem->particles();
  Snapshot s;
  s.time = m.dem->time();
  s.shearTime = 0.0;
  if (m.phase == Phase::shear) s.shearTime = m.dem->time() - m.phaseStart;
  if (m.phase == Phase::done) s.shearTime = m.config.protocol.shearDuration;
  s.angularVelocity = m.phase == Phase::shear ? m.omega() : 0.0;
  s.id = p.id;
  s.mobility = p.mobility;
  s.radius = p.radius;
  s.mass = p.mass;
  s.position = p.position;
  s.velocity = p.velocity;
  s.angularVelocityOfParticle = p.angularVelocity;
  s.contacts = m.dem->contacts();
  return s;
}

}  // namespace wetgran::dem
