#pragma once
// The field set of the micro-macro transition: per averaging volume, the sums over
// particles and contacts (and over samples in time) from which Eq. 13-15 follow.
// Everything is already in the local cylindrical basis of the point it came from.
//
// Particles: only free particles enter the mass, volume and momentum sums; the glued
// wall particles move kinematically and are not part of the material. Contacts: every
// contact that involves at least one free particle enters the contact stress, both
// halves (the wall particle's too, given to the cell next to the wall when the wall
// particle's centre lies on or behind the wall), so the wall's reaction on the material
// is in the stress of the cells next to a wall; wall-wall pairs are left out.
#include <cstddef>
#include <vector>

#include "dem/coarse_graining/cylindricalBasis.hpp"
#include "dem/coarse_graining/cylindricalGrid.hpp"
#include "dem/coarse_graining/kernel.hpp"
#include "dem/core/snapshot.hpp"

namespace wetgran::dem::cg {

struct CellSums {
  std::vector<double> count;         // sum of weights of free particles
  std::vector<double> mass;          // sum m_i w
  std::vector<double> volume;        // sum V_i w (Eq. 13)
  std::vector<Vec3> momentum;        // sum m_i v_i w, components (r, phi, z) (Eq. 14)
  std::vector<double> angularMomentum;  // sum m_i (v_phi,i / r_i) w: the omega field
  std::vector<Mat3> velocityFlux;    // sum m_i v_i (x) v_i w (kinetic part of Eq. 15)
  std::vector<Mat3> contactMoment;   // sum over contact halves of -f (x) l w (Eq. 15)
  std::vector<Mat3> capillaryMoment; // the same for the capillary part of f alone
  // Per free particle, weighted like `count` (the same kernel weights): its touching
  // contacts (overlap > 0, with free or wall particles), its liquid bridges (Eq. 12:
  // touching or across a gap), and those of its bridges that span a gap (overlap <= 0).
  std::vector<double> touching;
  std::vector<double> bridges;
  std::vector<double> gapBridges;

  explicit CellSums(std::size_t cells = 0);
  std::size_t size() const { return count.size(); }
  void add(const CellSums& other);
};

// Adds one snapshot to `sums`. Particles: each free particle with its weight, and with its
// counts of touching contacts, bridges and gap bridges from the snapshot's contact records. Contacts: with centreInVolume each half of a contact goes
// to the cell of its particle's centre (Luding 2008, as in the paper); with a smooth
// kernel it is spread along its branch vector, centre to contact point (Weinhart et al.
// 2012). Throws std::invalid_argument if the snapshot's arrays disagree in length or
// a contact names a particle that does not exist.
void depositSnapshot(const Snapshot& snapshot, const CylindricalGrid& grid, const Kernel& kernel,
                     CellSums& sums);

// Number of points on a half branch vector of length `length` for the line integral
// of the smooth kernels (midpoint rule, at least 4 points per cell size or kernel width).
std::size_t branchQuadraturePoints(double length, const CylindricalGrid& grid, const Kernel& kernel);

}  // namespace wetgran::dem::cg
