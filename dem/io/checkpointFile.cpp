#include "dem/io/checkpointFile.hpp"

#include <cmath>
#include <stdexcept>

#include "common/version.hpp"
#include "dem/io/bridgeEventColumns.hpp"
#include "dem/io/particleColumns.hpp"
#include "dem/io/runId.hpp"
#include "common/atomicWrite.hpp"
#include "common/hdf5File.hpp"
#include "dem/config/configReader.hpp"
#include "dem/io/stateChecks.hpp"

namespace wetgran::dem::io {

using common::Hdf5File;
using common::writeAtomically;

namespace {

template <class T, class Get>
std::vector<T> column(const std::vector<PairHistory>& histories, Get get) {
  std::vector<T> out;
  out.reserve(histories.size());
  for (const PairHistory& h : histories) out.push_back(get(h));
  return out;
}

template <class T>
std::vector<T> readColumn(const Hdf5File& file, const std::string& name, std::size_t rows,
                          std::vector<T> (Hdf5File::*read)(const std::string&) const) {
  std::vector<T> values = (file.*read)(name);
  requireRows(file, name, values.size(), rows, ParticleFile::checkpoint);
  return values;
}

// The physical check on load (dem/io/stateChecks): the state must be one a run can
// continue from, in the cell its own configuration describes.
void checkState(const std::string& path, const Checkpoint& c) {
  const RheometerState& s = c.state;
  requireFinite(path, "/state attribute 'time'", s.time);
  requireFinite(path, "/state attribute 'phaseStartTime'", s.phaseStartTime);
  requireFinite(path, "/state attribute 'wallAngle'", s.wallAngle);
  if (s.step < 0 || s.stepsSinceResort < 0) {
    throw std::runtime_error(path + ": /state attribute 'step' or 'stepsSinceResort' is negative "
                             "(damaged or not written by a run)");
  }
  checkParticleValues(path, s.particles);
  const auto& reference = s.neighbourReference;  // positions at the last list rebuild
  if (!reference.empty() && reference.size() != s.particles.size()) {
    throw std::runtime_error(path + ": dataset '/state/neighbourReference' has " +
                             std::to_string(reference.size()) + " rows, expected " +
                             std::to_string(s.particles.size()) + " (corrupt checkpoint)");
  }
  for (std::size_t k = 0; k < reference.size(); ++k) {
    requireFinite(path, "dataset '/state/neighbourReference', row " + std::to_string(k),
                  reference[k].x() + reference[k].y() + reference[k].z());
  }
  checkHistories(path, s.histories, s.particles);
  // An empty text only comes from programs that write files themselves (never `run`,
  // and `resume` refuses it); without a cell there is no cell to check against.
  if (!c.configText.empty()) {
    checkInsideCell(path, s.particles, configFromText(c.configText, path + ":/metadata/config"));
  }
}

}  // namespace

void writeCheckpoint(const std::string& path, const RheometerState& state, const RunConfig& config) {
  const Particles& p = state.particles;
  writeAtomically(path, [&](const std::string& temporary) {
    Hdf5File file(temporary, Hdf5File::Mode::create, path);  // errors name the target
    file.enableChecksums();
    file.setAttribute("/", "format", std::string(checkpointFormat));
    file.setAttribute("/", "formatVersion", std::int64_t{checkpointFormatVersion});

    file.createGroup("/metadata");
    file.setAttribute("/metadata", "version", versionString());
    file.setAttribute("/metadata", "name", config.name);
    file.setAttribute("/metadata", runIdAttribute, config.runId);
    file.writeText("/metadata/config", config.sourceText);

    file.createGroup("/state");
    file.setAttribute("/state", "phase", static_cast<std::int64_t>(state.phase));
    file.setAttribute("/state", "step", state.step);
    file.setAttribute("/state", "time", state.time);
    file.setAttribute("/state", "phaseStartTime", state.phaseStartTime);
    file.setAttribute("/state", "wallAngle", state.wallAngle);
    file.setAttribute("/state", "stepsSinceResort", state.stepsSinceResort);
    file.setAttribute("/state", "stepsSinceRebuild", state.stepsSinceRebuild);
    // Fill phase only: with it a resumed fill needs not re-draw the fill to learn it.
    if (state.fillDuration > 0.0) file.setAttribute("/state", "fillDuration", state.fillDuration);
    // The confining lid's state (a run with a lid; confiningLid.hpp).
    if (config.lid.present()) {
      file.setAttribute("/state", "lidHeight", state.lid.height);
      file.setAttribute("/state", "lidVelocity", state.lid.velocity);
      file.setAttribute("/state", "lidForceSum", state.lid.forceSum);
      file.setAttribute("/state", "lidForceSteps", state.lid.forceSteps);
    }
    // Positions at the last neighbour-list rebuild (slot order): with them the resumed
    // run rebuilds the same list and keeps the order of the force sums.
    file.write("/state/neighbourReference", state.neighbourReference);

    file.createGroup("/particles");
    writeParticleColumns(file, p, ParticleFile::checkpoint);

    const auto& h = state.histories;
    file.createGroup("/histories");
    file.write("/histories/idLow", column<std::uint64_t>(h, [](const PairHistory& x) { return x.idLow; }));
    file.write("/histories/idHigh", column<std::uint64_t>(h, [](const PairHistory& x) { return x.idHigh; }));
    file.write("/histories/tangentialSpring",
               column<Vec3>(h, [](const PairHistory& x) { return x.tangentialSpring; }));
    file.write("/histories/rollingSpring",
               column<Vec3>(h, [](const PairHistory& x) { return x.rollingSpring; }));
    file.write("/histories/torsionSpring",
               column<Vec3>(h, [](const PairHistory& x) { return x.torsionSpring; }));
    file.write("/histories/bridgeIntact", column<std::uint8_t>(h, [](const PairHistory& x) {
                 return static_cast<std::uint8_t>(x.bridgeIntact ? 1 : 0);
               }));
    // The frame of each record's springs (PairHistory::storedImage): with it a resume
    // restores the springs of seam pairs bit for bit. Absent in older checkpoints.
    file.write("/histories/storedImage",
               column<std::uint8_t>(h, [](const PairHistory& x) { return x.storedImage; }));
    // The bridge events since the last snapshot file (counting only; absent when not recording).
    writeBridgeEvents(file, state.bridgeEvents);
    file.close();
  });
}

Checkpoint readCheckpoint(const std::string& path) {
  const Hdf5File file(path, Hdf5File::Mode::read);
  std::string format;
  try {
    format = file.textAttribute("/", "format");
  } catch (const std::runtime_error&) {
  }
  if (format != checkpointFormat) {
    throw std::runtime_error(path + ": not a wetgran-dem checkpoint (root attribute 'format' is '" +
                             format + "', expected '" + checkpointFormat + "')");
  }
  const std::int64_t formatVersion = file.integerAttribute("/", "formatVersion");
  if (formatVersion != checkpointFormatVersion) {
    throw std::runtime_error(path + ": checkpoint format version " + std::to_string(formatVersion) +
                             ", this program reads version " +
                             std::to_string(checkpointFormatVersion));
  }
  Checkpoint c;
  c.version = file.textAttribute("/metadata", "version");
  c.configText = file.readText("/metadata/config");
  if (file.hasAttribute("/metadata", runIdAttribute)) c.runId = file.textAttribute("/metadata", runIdAttribute);

  RheometerState& s = c.state;
  const std::int64_t phase = file.integerAttribute("/state", "phase");
  if (phase < 0 || phase > static_cast<std::int64_t>(Phase::done)) {
    throw std::runtime_error(path + ": /state phase " + std::to_string(phase) + " is unknown");
  }
  s.phase = static_cast<Phase>(phase);
  s.step = file.integerAttribute("/state", "step");
  s.time = file.doubleAttribute("/state", "time");
  s.phaseStartTime = file.doubleAttribute("/state", "phaseStartTime");
  s.wallAngle = file.doubleAttribute("/state", "wallAngle");
  s.stepsSinceResort = file.integerAttribute("/state", "stepsSinceResort");
  s.neighbourReference = file.readVec3("/state/neighbourReference");
  // Absent from checkpoints written before the list's moving frame (dem/engine/listFrame.hpp).
  if (file.hasAttribute("/state", "stepsSinceRebuild")) {
    s.stepsSinceRebuild = file.integerAttribute("/state", "stepsSinceRebuild");
    if (s.stepsSinceRebuild < 0)
      throw std::runtime_error(path + ": /state attribute 'stepsSinceRebuild' is negative (" +
                               std::to_string(s.stepsSinceRebuild) + "), expected >= 0");
  }
  if (file.hasAttribute("/state", "fillDuration")) {
    s.fillDuration = file.doubleAttribute("/state", "fillDuration");
    if (!(s.fillDuration > 0.0) || !std::isfinite(s.fillDuration)) {
      throw std::runtime_error(path + ": /state attribute fillDuration is " +
                               std::to_string(s.fillDuration) + ", expected a time > 0 s");
    }
  }

  if (file.hasAttribute("/state", "lidHeight")) {
    s.lid.height = file.doubleAttribute("/state", "lidHeight");
    s.lid.velocity = file.doubleAttribute("/state", "lidVelocity");
    s.lid.forceSum = file.doubleAttribute("/state", "lidForceSum");
    s.lid.forceSteps = file.integerAttribute("/state", "lidForceSteps");
    requireFinite(path, "/state attribute 'lidHeight'", s.lid.height);
    requireFinite(path, "/state attribute 'lidVelocity'", s.lid.velocity);
    requireFinite(path, "/state attribute 'lidForceSum'", s.lid.forceSum);
  }

  readParticleColumns(file, s.particles, ParticleFile::checkpoint);

  const auto idLow = file.readUint64("/histories/idLow");
  const std::size_t m = idLow.size();
  const auto idHigh = readColumn(file, "/histories/idHigh", m, &Hdf5File::readUint64);
  const auto tangential = readColumn(file, "/histories/tangentialSpring", m, &Hdf5File::readVec3);
  const auto rolling = readColumn(file, "/histories/rollingSpring", m, &Hdf5File::readVec3);
  const auto torsion = readColumn(file, "/histories/torsionSpring", m, &Hdf5File::readVec3);
  const auto bridge = readColumn(file, "/histories/bridgeIntact", m, &Hdf5File::readUint8);
  // Older checkpoints hold every record in the canonical form (storedImage 0).
  std::vector<std::uint8_t> storedImage(m, 0);
  if (file.exists("/histories/storedImage")) {
    storedImage = readColumn(file, "/histories/storedImage", m, &Hdf5File::readUint8);
  }
  s.histories.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    if (storedImage[k] > 2) {
      throw std::runtime_error(path + ": /histories/storedImage[" + std::to_string(k) + "] is " +
                               std::to_string(int(storedImage[k])) + ", expected 0, 1 or 2");
    }
    s.histories[k] = PairHistory{idLow[k],    idHigh[k],     tangential[k], rolling[k],
                                 torsion[k], bridge[k] != 0, storedImage[k]};
  }
  if (!file.hasChecksums()) warnUnverified(path, "checkpoint");
  checkState(path, c);
  s.bridgeEvents = readBridgeEvents(file, s.time);
  return c;
}

}  // namespace wetgran::dem::io
