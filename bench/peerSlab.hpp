#pragma once
// The LIGGGHTS peer system (bench/peer/in.bench) set up in wetgran's generic DEM layer:
// the same particles, contact law, walls, drive, time step and skin.
//
//   LIGGGHTS                                   wetgran
//   boundary p f f, box length Lx              PeriodicKind::cartesianX, length Lx
//   zwall, ywall0 (primitive planes)           PlanarWall z = 0, y = 0
//   ywall1 ... shear x U                       PlanarWall y = Ly, surface velocity (U, 0, 0)
//   group bots (z < zb, y <= ys), not moved    Mobility::staticWall
//   group botm (z < zb, y > ys), move linear U Mobility::rotatingWall + WallMotion translation U
//   fix nve/sphere on the rest                 Mobility::free (velocity Verlet)
//   hooke/stiffness, absolute damping          Eq. 8-10 with k_n, k_t, gamma_n, gamma_t, mu_C
#include <cstddef>

#include "bench/liggghtsData.hpp"
#include "bench/peerInput.hpp"
#include "dem/core/particles.hpp"
#include "dem/engine/demEngine.hpp"

namespace wetgran::bench {

struct PeerSlab {
  dem::DemEngineSettings settings;
  dem::Particles particles;
  std::size_t staticBottom = 0;  // glued particles at rest
  std::size_t movingBottom = 0;  // glued particles moving with U
};

PeerSlab makePeerSlab(const PeerPacking& packing, const PeerParameters& peer);

}  // namespace wetgran::bench
