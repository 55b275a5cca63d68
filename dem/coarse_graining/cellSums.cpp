#include "dem/coarse_graining/cellSums.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace wetgran::dem::cg {

namespace {
constexpr double pi = 3.14159265358979323846;

void checkSnapshot(const Snapshot& s) {
  const std::size_t n = s.id.size();
  auto check = [&](std::size_t size, const char* name) {
    if (size != n) {
      std::ostringstream msg;
      msg << "coarse graining: snapshot at t = " << s.time << " s has " << size << " entries in '"
          << name << "' but " << n << " particle ids";
      throw std::invalid_argument(msg.str());
    }
  };
  check(s.mobility.size(), "mobility");
  check(s.radius.size(), "radius");
  check(s.mass.size(), "mass");
  check(s.position.size(), "position");
  check(s.velocity.size(), "velocity");
  for (std::size_t c = 0; c < s.contacts.size(); ++c) {
    const ContactRecord& k = s.contacts[c];
    if (k.i >= n || k.j >= n || k.i == k.j) {
      std::ostringstream msg;
      msg << "coarse graining: snapshot at t = " << s.time << " s, contact " << c << " joins particles "
          << k.i << " and " << k.j << " but there are " << n << " particles";
      throw std::invalid_argument(msg.str());
    }
  }
}

// Deposits one contact half: particle at x, force f on it, branch vector l to the
// contact point, capillary part fc. The moment -f (x) l is compressive-positive
// (Luding 2008): a repulsive contact gives a positive pressure.
// intoGrid: the half of a wall particle, whose centre lies on or behind the wall (the
// engine glues wall particles with their centres on r_i, r_o and z = 0): it is given to
// the cell next to the wall, so that every contact with the material counts whole.
void depositHalf(const Vec3& x, const Vec3& f, const Vec3& fc, const Vec3& l, double pointWeight,
                 bool intoGrid, const CylindricalGrid& grid, const Kernel& kernel, CellSums& sums,
                 std::vector<CellWeight>& w) {
  const Mat3 q = cylindricalBasis(x);
  const Vec3 fl = q * f, ll = q * l;
  const Mat3 moment = -(fl * ll.transpose());
  double r = radialCoordinate(x), z = x.z();
  if (intoGrid) {
    r = std::clamp(r, grid.rMin(), std::nextafter(grid.rMax(), grid.rMin()));
    z = std::clamp(z, grid.zMin(), std::nextafter(grid.zMax(), grid.zMin()));
  }
  kernel.weights(grid, r, z, w);
  for (const CellWeight& cw : w) sums.contactMoment[cw.cell] += pointWeight * cw.weight * moment;
  // A contact without a bridge (every contact of a dry run) adds only zeros to the
  // capillary sums, which start at +0 and so stay as they are: left out, same bits.
  if (fc.x() == 0.0 && fc.y() == 0.0 && fc.z() == 0.0) return;
  const Mat3 capMoment = -((q * fc) * ll.transpose());
  for (const CellWeight& cw : w) sums.capillaryMoment[cw.cell] += pointWeight * cw.weight * capMoment;
}

// The rotation about z that carries vectors of i's frame into j's own (home) frame: the
// identity unless the pair interacts across the periodic seam of a sector, where the
// record's force is i's (i's frame) and j's branch vector is in j's frame
// (dem/engine/contactRecords.cpp). Across the seam the contact point seen from j's home,
// x_j + l_j, is the one seen from i, x_i + l_i, rotated back by the sector angle; the sign
// is the one that maps the two onto each other (a translation image, or a full ring,
// leaves vectors as they are). Returns (cos, sin) of the angle.
std::pair<double, double> intoFrameOfJ(const ContactRecord& k, const Snapshot& s, double sectorAngle) {
  const Vec3 ci = s.position[k.i] + k.branchI, cj = s.position[k.j] + k.branchJ;
  const double reach = k.branchI.norm() + k.branchJ.norm();
  if ((ci - cj).norm() <= reach || !(sectorAngle < 2.0 * pi)) return {1.0, 0.0};
  const double c = std::cos(sectorAngle), sn = std::sin(sectorAngle);
  for (const double sign : {1.0, -1.0}) {
    // Rotating i's contact point by sign * angle must give j's.
    const Vec3 rotated(c * ci.x() - sign * sn * ci.y(), sign * sn * ci.x() + c * ci.y(), ci.z());
    if ((rotated - cj).norm() <= reach) return {c, sign * sn};
  }
  return {1.0, 0.0};
}

Vec3 rotatedAboutZ(const Vec3& v, std::pair<double, double> cs) {
  if (cs.second == 0.0) return v;  // not across a seam: the vector as it is, bit for bit
  return Vec3(cs.first * v.x() - cs.second * v.y(), cs.second * v.x() + cs.first * v.y(), v.z());
}

void depositContactHalf(const Vec3& centre, const Vec3& f, const Vec3& fc, const Vec3& l, bool wall,
                        const CylindricalGrid& grid, const Kernel& kernel, CellSums& sums,
                        std::vector<CellWeight>& w) {
  if (kernel.kind() == AveragingKernel::centreInVolume) {
    depositHalf(centre, f, fc, l, 1.0, wall, grid, kernel, sums, w);
    return;
  }
  // Line integral int_0^1 psi(x + s l) ds (Weinhart et al. 2012, Eq. 30), midpoint rule;
  // each point expresses f (x) l in the local basis of that point.
  const std::size_t n = branchQuadraturePoints(l.norm(), grid, kernel);
  const double weight = 1.0 / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double s = (static_cast<double>(k) + 0.5) * weight;
    depositHalf(centre + s * l, f, fc, l, weight, wall, grid, kernel, sums, w);
  }
}
}  // namespace

CellSums::CellSums(std::size_t cells)
    : count(cells, 0.0),
      mass(cells, 0.0),
      volume(cells, 0.0),
      momentum(cells, Vec3::Zero()),
      angularMomentum(cells, 0.0),
      velocityFlux(cells, Mat3::Zero()),
      contactMoment(cells, Mat3::Zero()),
      capillaryMoment(cells, Mat3::Zero()),
      touching(cells, 0.0),
      bridges(cells, 0.0),
      gapBridges(cells, 0.0) {}

void CellSums::add(const CellSums& o) {
  if (o.size() != size()) throw std::invalid_argument("coarse graining: adding sums of different grids");
  for (std::size_t c = 0; c < size(); ++c) {
    count[c] += o.count[c];
    mass[c] += o.mass[c];
    volume[c] += o.volume[c];
    momentum[c] += o.momentum[c];
    angularMomentum[c] += o.angularMomentum[c];
    velocityFlux[c] += o.velocityFlux[c];
    contactMoment[c] += o.contactMoment[c];
    capillaryMoment[c] += o.capillaryMoment[c];
    touching[c] += o.touching[c];
    bridges[c] += o.bridges[c];
    gapBridges[c] += o.gapBridges[c];
  }
}

std::size_t branchQuadraturePoints(double length, const CylindricalGrid& grid, const Kernel& kernel) {
  const double resolution = std::min({grid.radialSize(), grid.verticalSize(), kernel.width()}) / 4.0;
  const double n = std::ceil(length / resolution);
  return static_cast<std::size_t>(std::clamp(n, 1.0, 64.0));
}

void depositSnapshot(const Snapshot& s, const CylindricalGrid& grid, const Kernel& kernel, CellSums& sums) {
  checkSnapshot(s);
  if (sums.size() != grid.size()) throw std::invalid_argument("coarse graining: sums do not match the grid");
  std::vector<CellWeight> w;
  w.reserve(64);
  // Per particle: touching contacts (n_c), liquid bridges, bridges across a gap. A pair
  // with a wall particle counts for the free particle (the wall is its neighbour too).
  const std::size_t n = s.size();
  std::vector<double> touching(n, 0.0), bridges(n, 0.0), gapBridges(n, 0.0);
  for (const ContactRecord& k : s.contacts) {
    const double touches = k.overlap > 0.0 ? 1.0 : 0.0;
    const double bridge = k.bridge ? 1.0 : 0.0, gap = k.bridge && !(k.overlap > 0.0) ? 1.0 : 0.0;
    for (const std::uint32_t i : {k.i, k.j}) {
      touching[i] += touches;
      bridges[i] += bridge;
      gapBridges[i] += gap;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (s.mobility[i] != Mobility::free) continue;
    const Vec3& x = s.position[i];
    const double r = radialCoordinate(x);
    kernel.weights(grid, r, x.z(), w);
    if (w.empty()) continue;
    const Vec3 v = cylindricalBasis(x) * s.velocity[i];
    const double m = s.mass[i];
    const double vol = 4.0 / 3.0 * pi * s.radius[i] * s.radius[i] * s.radius[i];
    const double omega = r > 0.0 ? v.y() / r : 0.0;
    const Mat3 flux = m * v * v.transpose();
    for (const CellWeight& cw : w) {
      sums.count[cw.cell] += cw.weight;
      sums.mass[cw.cell] += cw.weight * m;
      sums.volume[cw.cell] += cw.weight * vol;
      sums.momentum[cw.cell] += cw.weight * m * v;
      sums.angularMomentum[cw.cell] += cw.weight * m * omega;
      sums.velocityFlux[cw.cell] += cw.weight * flux;
      sums.touching[cw.cell] += cw.weight * touching[i];
      sums.bridges[cw.cell] += cw.weight * bridges[i];
      sums.gapBridges[cw.cell] += cw.weight * gapBridges[i];
    }
  }
  for (const ContactRecord& k : s.contacts) {
    const bool freeI = s.mobility[k.i] == Mobility::free;
    const bool freeJ = s.mobility[k.j] == Mobility::free;
    if (!freeI && !freeJ) continue;
    depositContactHalf(s.position[k.i], k.force, k.capillaryForce, k.branchI, !freeI, grid, kernel, sums, w);
    // j's half of -f (x) l (Eq. 15) in j's own frame, like its position and branch vector.
    const auto toJ = intoFrameOfJ(k, s, grid.sectorAngle());
    depositContactHalf(s.position[k.j], rotatedAboutZ(-k.force, toJ), rotatedAboutZ(-k.capillaryForce, toJ),
                       k.branchJ, !freeJ, grid, kernel, sums, w);
  }
}

}  // namespace wetgran::dem::cg
