// The split-bottom rheometer (paper section 3.5), an experiment driving the engine
// (dem/engine): build the cell, fill, settle, shear.
#include "dem/experiments/splitBottom/splitBottomRheometer.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dem/config/configRules.hpp"
#include "dem/config/contactStiffness.hpp"
#include "dem/engine/demEngine.hpp"
#include "dem/experiments/splitBottom/confiningLid.hpp"
#include "dem/experiments/splitBottom/splitBottomCell.hpp"

namespace wetgran::dem {

namespace {

constexpr double kGravity = 9.81;
constexpr double kPacking = 0.62;       // random packing of nearly frictionless spheres
constexpr int kSettleCheckInterval = 100;  // steps between kinetic-energy checks

// A RunConfig made in code (tests, benchmarks) has not been through the reader: apply
// the cell's rules (dem/config/configRules, the one place they live) before building.
void checkConfiguration(const RunConfig& c) {
  const auto violations =
      config::cellRuleViolations(c, c.sourceFile.empty() ? "configuration" : c.sourceFile);
  if (violations.empty()) return;
  std::string m = violations.front().message;
  for (std::size_t k = 1; k < violations.size(); ++k) m += "\n" + violations[k].message;
  throw std::invalid_argument(m);
}

DemEngineSettings settingsFor(const RunConfig& c) {
  DemEngineSettings s;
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

// The fill lasts as long as a free fall from its top: t = sqrt(2 z_top / g).
double fillDurationFrom(double fillTop) { return std::sqrt(2.0 * fillTop / kGravity); }

// Where the lid waits during the fill: clear of the highest fill particle.
double lidStartHeight(const RunConfig& c, double fillTop) { return fillTop + 1.5 * c.material.diameter; }

// Builds the particles of a fresh run; returns the top of the fill (for its duration).
Particles buildCell(const RunConfig& c, double& fillTop) {
  Particles p;
  std::uint64_t nextId = 0;
  const std::size_t n = fillParticleCount(c.cell, c.material, kPacking);
  if (n == 0) throw std::invalid_argument("cell: no particles fit into the cell");
  // Fill first (ids 0..n-1 are the free particles), then the walls up to the fill top
  // (and above the lid that waits over it), then the lid.
  fillTop = addFillParticles(c.cell, c.material, c.protocol, n, p, nextId);
  const double d = c.material.diameter;
  const double wallTop = c.lid.present() ? lidStartHeight(c, fillTop) + d : fillTop + d;
  addRoughWalls(c.cell, c.material, wallTop, c.protocol.seed, p, nextId);
  if (c.lid.present()) ConfiningLid(c, c.cell.fillHeight).addGrains(c, lidStartHeight(c, fillTop), p, nextId);
  return p;
}

// The fill duration a resumed run needs: none after the fill (it is read only during
// the fill phase), else the state's own (the checkpoint's /state fillDuration). Only a
// fill-phase state without it (a checkpoint older than that attribute) makes the fill's
// positions be drawn again, the free particles alone (not the walls, not the engine).
double resumedFillDuration(const RunConfig& c, const RheometerState& state) {
  if (state.phase != Phase::fill) return 0.0;
  if (state.fillDuration > 0.0) return state.fillDuration;
  Particles fill;
  std::uint64_t nextId = 0;
  const std::size_t n = fillParticleCount(c.cell, c.material, kPacking);
  return fillDurationFrom(addFillParticles(c.cell, c.material, c.protocol, n, fill, nextId));
}

}  // namespace

struct SplitBottomRheometer::Impl {
  RunConfig config;
  std::unique_ptr<DemEngine> dem;
  Phase phase = Phase::fill;
  double phaseStart = 0.0;
  double wallAngle = 0.0;
  double fillDuration = 0.0;
  std::size_t freeCount = 0;
  double bridgeEventsSince = 0.0;  // simulated time of the last takeBridgeEvents() (while recording)
  std::unique_ptr<ConfiningLid> lid;  // null: a free surface
  LidState lidState;
  double grainMass = 0.0;  // of a mean grain, for the lid's share of the settle criterion

  // The lid rests during the fill, then follows its force balance (confiningLid.hpp).
  bool lidActive() const { return lid && phase != Phase::fill && phase != Phase::done; }

  // At the end of the fill the lid is lowered onto the packing (to one grain above the
  // highest free grain's top), so that it falls a diameter at most, not the fill's height.
  void lowerLid() {
    Particles& p = dem->mutableParticles();
    double top = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.mobility[i] == Mobility::free) top = std::max(top, p.position[i].z() + p.radius[i]);
    const double z = top + 0.5 * config.material.diameter + 0.05 * config.material.diameter;
    if (z >= lidState.height) return;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (isLid(p.mobility[i])) p.position[i].z() = z;
    lidState.height = z;
  }

  // After a step: the lid's height moved with the velocity the step used; its new
  // velocity from the forces of the step.
  void stepLid(double usedVelocity) {
    lidState.height += dem->timeStep() * usedVelocity;
    lid->advance(ConfiningLid::contactForce(dem->particles()), dem->timeStep(), lidState);
    dem->setLidVelocity(lidState.velocity);
  }

  void setUpLid(double height) {
    grainMass = config.material.density * M_PI / 6.0 * std::pow(config.material.diameter, 3);
    if (!config.lid.present()) return;
    lid = std::make_unique<ConfiningLid>(config, config.cell.fillHeight);
    lidState.height = height;
  }

  double omega() const { return 2.0 * M_PI * config.cell.rotationFrequency; }

  void enter(Phase next) {
    if (lid && phase == Phase::fill && next != Phase::fill) lowerLid();
    phase = next;
    phaseStart = dem->time();
    WallMotion m = dem->wallMotion();
    m.angularVelocity = next == Phase::shear ? omega() : 0.0;
    if (!lidActive()) lidState.velocity = 0.0;
    m.lidVelocity = lidState.velocity;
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
        // With a lid, it too must be at rest: moving no faster than a grain of that energy.
        const double lidKe = 0.5 * grainMass * lidState.velocity * lidState.velocity;
        if (ke < config.protocol.settleKineticEnergyPerParticle &&
            lidKe < config.protocol.settleKineticEnergyPerParticle) {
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

SplitBottomRheometer::SplitBottomRheometer(const RunConfig& config) : impl_(new Impl) {
  checkConfiguration(config);
  impl_->config = config;
  applyStiffnessKappa(impl_->config);  // as the reader does (a configuration made in code)
  double fillTop = 0.0;
  Particles p = buildCell(impl_->config, fillTop);
  impl_->fillDuration = fillDurationFrom(fillTop);
  impl_->dem.reset(new DemEngine(settingsFor(impl_->config), std::move(p)));
  impl_->freeCount = impl_->dem->freeParticleCount();
  impl_->setUpLid(lidStartHeight(impl_->config, fillTop));
}

SplitBottomRheometer::SplitBottomRheometer(const RunConfig& config, const RheometerState& state)
    : impl_(new Impl) {
  checkConfiguration(config);
  impl_->config = config;
  applyStiffnessKappa(impl_->config);
  impl_->fillDuration = resumedFillDuration(impl_->config, state);
  DemEngineSettings s = settingsFor(impl_->config);
  s.wallMotion.angularVelocity = state.phase == Phase::shear ? impl_->omega() : 0.0;
  DemListState list;
  list.reference = state.neighbourReference;
  list.stepsSinceResort = state.stepsSinceResort;
  list.stepsSinceRebuild = state.stepsSinceRebuild;
  impl_->dem.reset(new DemEngine(s, state.particles, state.histories, list));
  impl_->dem->setTime(state.time);
  impl_->dem->setStepCount(state.step);
  impl_->phase = state.phase;
  impl_->phaseStart = state.phaseStartTime;
  impl_->wallAngle = state.wallAngle;
  impl_->freeCount = impl_->dem->freeParticleCount();
  impl_->setUpLid(state.lid.height);
  impl_->lidState = state.lid;
  impl_->dem->setLidVelocity(state.lid.velocity);
  if (state.bridgeEvents.recorded) {
    impl_->dem->setBridgeEventRecording(true);
    impl_->dem->restoreBridgeEvents(state.bridgeEvents.events);
    impl_->bridgeEventsSince = state.bridgeEvents.since;
  }
}

SplitBottomRheometer::~SplitBottomRheometer() = default;
SplitBottomRheometer::SplitBottomRheometer(SplitBottomRheometer&&) noexcept = default;
SplitBottomRheometer& SplitBottomRheometer::operator=(SplitBottomRheometer&&) noexcept = default;

std::int64_t SplitBottomRheometer::advance(std::int64_t steps) {
  std::int64_t taken = 0;
  Impl& m = *impl_;
  while (taken < steps && m.phase != Phase::done) {
    const double lidVelocity = m.lidState.velocity;
    m.dem->step();
    if (m.lidActive()) m.stepLid(lidVelocity);
    if (m.phase == Phase::shear) m.wallAngle += m.omega() * m.dem->timeStep();
    ++taken;
    if (m.checkPhase()) break;
  }
  return taken;
}

Phase SplitBottomRheometer::phase() const { return impl_->phase; }
std::int64_t SplitBottomRheometer::step() const { return impl_->dem->stepCount(); }
double SplitBottomRheometer::time() const { return impl_->dem->time(); }
double SplitBottomRheometer::phaseTime() const { return impl_->dem->time() - impl_->phaseStart; }
double SplitBottomRheometer::timeStep() const { return impl_->dem->timeStep(); }
double SplitBottomRheometer::kineticEnergy() const { return impl_->dem->kineticEnergy(); }
std::size_t SplitBottomRheometer::particleCount() const { return impl_->dem->particles().size(); }
std::size_t SplitBottomRheometer::listRebuilds() const { return impl_->dem->rebuildCount(); }
std::size_t SplitBottomRheometer::freeParticleCount() const { return impl_->freeCount; }
const RunConfig& SplitBottomRheometer::config() const { return impl_->config; }
const Particles& SplitBottomRheometer::particles() const { return impl_->dem->particles(); }
double SplitBottomRheometer::wallAngularVelocity() const {
  return impl_->phase == Phase::shear ? impl_->omega() : 0.0;
}

BridgeEventLog SplitBottomRheometer::takeBridgeEvents() {
  Impl& m = *impl_;
  BridgeEventLog log;
  log.recorded = true;
  log.since = m.dem->time();
  if (m.dem->bridgeEventRecording()) {
    log.since = m.bridgeEventsSince;
    log.events = m.dem->takeBridgeEvents();
  }
  m.dem->setBridgeEventRecording(true);
  m.bridgeEventsSince = m.dem->time();
  return log;
}

void SplitBottomRheometer::stopBridgeEvents() {
  impl_->dem->setBridgeEventRecording(false);
  impl_->dem->takeBridgeEvents();
}

RheometerState SplitBottomRheometer::captureState() const {
  RheometerState s;
  s.particles = impl_->dem->particles();
  s.histories = impl_->dem->histories();
  s.phase = impl_->phase;
  s.step = impl_->dem->stepCount();
  s.time = impl_->dem->time();
  s.phaseStartTime = impl_->phaseStart;
  s.fillDuration = impl_->phase == Phase::fill ? impl_->fillDuration : 0.0;
  s.wallAngle = impl_->wallAngle;
  const DemListState list = impl_->dem->listState();
  s.neighbourReference = list.reference;
  s.stepsSinceResort = list.stepsSinceResort;
  s.stepsSinceRebuild = list.stepsSinceRebuild;
  s.lid = impl_->lidState;
  s.bridgeEvents.recorded = impl_->dem->bridgeEventRecording();
  if (s.bridgeEvents.recorded) {
    s.bridgeEvents.since = impl_->bridgeEventsSince;
    s.bridgeEvents.events = impl_->dem->bridgeEvents();
  }
  return s;
}

Snapshot SplitBottomRheometer::snapshot() const {
  const Impl& m = *impl_;
  const Particles& p = m.dem->particles();
  Snapshot s;
  s.time = m.dem->time();
  s.shearTime = 0.0;
  if (m.phase == Phase::shear) s.shearTime = m.dem->time() - m.phaseStart;
  if (m.phase == Phase::done) s.shearTime = m.config.protocol.shearDuration;
  s.wallAngularVelocity = wallAngularVelocity();
  s.id = p.id;
  s.mobility = p.mobility;
  s.radius = p.radius;
  s.mass = p.mass;
  s.position = p.position;
  s.velocity = p.velocity;
  s.angularVelocity = p.angularVelocity;
  s.contacts = m.dem->contacts();
  s.lid = lidReading();  // the force of this step; a snapshot file takes the mean (takeLidForce)
  return s;
}

LidReading SplitBottomRheometer::takeLidForce() {
  Impl& m = *impl_;
  LidReading r = lidReading();
  if (!r.present) return r;
  if (m.lidState.forceSteps > 0) r.force = m.lidState.forceSum / double(m.lidState.forceSteps);
  m.lidState.forceSum = 0.0;
  m.lidState.forceSteps = 0;
  return r;
}

LidReading SplitBottomRheometer::lidReading() const {
  const Impl& m = *impl_;
  LidReading r;
  if (!m.lid) return r;
  r.present = true;
  r.height = m.lidState.height;
  r.area = m.lid->area();
  r.confiningPressure = m.lid->pressure();
  r.force = ConfiningLid::contactForce(m.dem->particles());
  r.velocity = m.lidState.velocity;
  return r;
}

const ConfiningLid* SplitBottomRheometer::lid() const { return impl_->lid.get(); }

}  // namespace wetgran::dem
