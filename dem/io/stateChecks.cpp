#include "dem/io/stateChecks.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace wetgran::dem::io {

namespace {

[[noreturn]] void refuse(const std::string& file, const std::string& dataset, std::size_t row,
                         const std::string& what) {
  throw std::runtime_error(file + ": dataset '" + dataset + "', row " + std::to_string(row) + ": " +
                           what + " (damaged or not written by a run)");
}

std::string particle(const Particles& p, std::size_t row) {
  return "particle id " + std::to_string(p.id[row]);
}

std::string text(const Vec3& v) {
  std::ostringstream out;
  out.precision(6);
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

void requirePositive(const std::string& file, const Particles& p, const char* name,
                     const std::vector<double>& values) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!(std::isfinite(values[k]) && values[k] > 0.0)) {
      refuse(file, std::string("/particles/") + name, k,
             particle(p, k) + ": " + std::to_string(values[k]) + " is not finite and positive");
    }
  }
}

void requireFiniteRows(const std::string& file, const Particles& p, const char* name,
                       const std::vector<Vec3>& values) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!finite(values[k])) {
      refuse(file, std::string("/particles/") + name, k,
             particle(p, k) + ": " + text(values[k]) + " is not finite");
    }
  }
}

}  // namespace

void warnUnverified(const std::string& file, const char* kind) {
  std::cerr << "warning: " << file << ": this " << kind
            << " has no checksums (written by an older wetgran); its bytes cannot be verified, "
               "only its values checked"
            << std::endl;
}

void requireFinite(const std::string& file, const std::string& where, double value) {
  if (!std::isfinite(value)) {
    throw std::runtime_error(file + ": " + where + " is " + std::to_string(value) +
                             ", not a finite number (damaged or not written by a run)");
  }
}

void checkParticleValues(const std::string& file, const Particles& p) {
  requirePositive(file, p, "radius", p.radius);
  requirePositive(file, p, "mass", p.mass);
  requirePositive(file, p, "inertia", p.inertia);  // empty in snapshots
  requireFiniteRows(file, p, "position", p.position);
  requireFiniteRows(file, p, "velocity", p.velocity);
  requireFiniteRows(file, p, "angularVelocity", p.angularVelocity);
  requireFiniteRows(file, p, "force", p.force);
  requireFiniteRows(file, p, "torque", p.torque);
  // Ids are the pairs' keys (contact histories): two particles with one id would share
  // springs. Sorted (id, row) pairs find a repeat in N log N.
  std::vector<std::pair<std::uint64_t, std::size_t>> byId(p.id.size());
  for (std::size_t k = 0; k < p.id.size(); ++k) byId[k] = {p.id[k], k};
  std::sort(byId.begin(), byId.end());
  for (std::size_t k = 1; k < byId.size(); ++k) {
    if (byId[k].first == byId[k - 1].first) {
      refuse(file, "/particles/id", byId[k].second,
             "id " + std::to_string(byId[k].first) + " appears twice (rows " +
                 std::to_string(byId[k - 1].second) + " and " + std::to_string(byId[k].second) + ")");
    }
  }
}

void checkInsideCell(const std::string& file, const Particles& p, const RunConfig& config) {
  const CellGeometry& cell = config.cell;
  const double d = config.material.diameter;
  const double alpha = cell.sectorAngle.radians();
  const bool sector = alpha < 2.0 * M_PI - 1e-12;
  // The rough walls' top: the highest glued particle (they never move in z).
  double wallTop = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.mobility[k] != Mobility::free) wallTop = std::max(wallTop, p.position[k].z());
  }
  // A wall glued absurdly high would lift the limit with it: the walls are built to
  // the top of the fill plus a diameter, a few fill heights at the loosest fill.
  const double ceiling = 10.0 * (cell.fillHeight + d);
  const double top = std::min(std::max(wallTop, cell.fillHeight), ceiling) + cell.fillHeight;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3& x = p.position[k];
    const double r = std::hypot(x.x(), x.y());
    bool inside = r >= cell.innerRadius - d && r <= cell.outerRadius + d && x.z() >= -d && x.z() <= top;
    if (inside && sector) {
      const double tolerance = d / std::max(r, cell.innerRadius);
      double phi = std::atan2(x.y(), x.x());
      if (phi < -tolerance) phi += 2.0 * M_PI;
      inside = phi <= alpha + tolerance;
    }
    if (!inside) {
      std::ostringstream where;
      where.precision(6);
      where << particle(p, k) << ": x = " << text(x) << " m is outside the cell (r = " << r
            << " m, allowed " << cell.innerRadius - d << " to " << cell.outerRadius + d
            << " m; z allowed " << -d << " to " << top << " m"
            << (sector ? "; within the sector" : "") << ")";
      refuse(file, "/particles/position", k, where.str());
    }
  }
}

void checkHistories(const std::string& file, const std::vector<PairHistory>& histories,
                    const Particles& p) {
  std::vector<std::uint64_t> ids = p.id;
  std::sort(ids.begin(), ids.end());
  auto known = [&](std::uint64_t id) { return std::binary_search(ids.begin(), ids.end(), id); };
  for (std::size_t k = 0; k < histories.size(); ++k) {
    const PairHistory& h = histories[k];
    if (!known(h.idLow)) refuse(file, "/histories/idLow", k, "id " + std::to_string(h.idLow) + " is no particle's");
    // A particle's contact with a planar wall (the backstop under the bottom) is kept
    // with the wall's id as idHigh (dem/core/pairHistory.hpp).
    if (!known(h.idHigh) && !isWallHistoryId(h.idHigh))
      refuse(file, "/histories/idHigh", k, "id " + std::to_string(h.idHigh) + " is no particle's nor a wall's");
    if (h.idLow >= h.idHigh) {
      refuse(file, "/histories/idLow", k,
             "pair (" + std::to_string(h.idLow) + ", " + std::to_string(h.idHigh) + ") is not idLow < idHigh");
    }
    if (k > 0 && std::make_pair(histories[k - 1].idLow, histories[k - 1].idHigh) >=
                     std::make_pair(h.idLow, h.idHigh)) {
      refuse(file, "/histories/idLow", k, "pairs are not sorted by (idLow, idHigh) without repeats");
    }
    for (const auto& [name, spring] : {std::pair<const char*, const Vec3*>{"tangentialSpring", &h.tangentialSpring},
                                       {"rollingSpring", &h.rollingSpring},
                                       {"torsionSpring", &h.torsionSpring}}) {
      if (!finite(*spring)) refuse(file, std::string("/histories/") + name, k, text(*spring) + " is not finite");
    }
  }
}

void checkContacts(const std::string& file, const std::vector<ContactRecord>& contacts) {
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const ContactRecord& c = contacts[k];
    if (c.i == c.j) refuse(file, "/contacts/j", k, "a particle in contact with itself (i = j)");
    for (const auto& [name, v] : {std::pair<const char*, const Vec3*>{"force", &c.force},
                                  {"capillaryForce", &c.capillaryForce},
                                  {"branchI", &c.branchI},
                                  {"branchJ", &c.branchJ}}) {
      if (!finite(*v)) refuse(file, std::string("/contacts/") + name, k, text(*v) + " is not finite");
    }
    if (!std::isfinite(c.overlap)) refuse(file, "/contacts/overlap", k, "the overlap is not finite");
  }
}

}  // namespace wetgran::dem::io
