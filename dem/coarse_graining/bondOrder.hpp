#pragma once
// Bond-orientational order of a packing (Steinhardt, Nelson & Ronchetti 1983; the
// solid-like criterion of ten Wolde, Ruiz-Montero & Frenkel 1996): how crystalline the
// free particles of a split-bottom run are. Issue 10: a lattice fill of monodisperse,
// nearly frictionless spheres over a close-packed bottom can template a crystal that
// slides as a block; the paper's poured cell is amorphous.
//
// For particle i with neighbours j (centres closer than `cutOff`):
//   q_6m(i) = 1/N_b(i) sum_j Y_6m(r_ij / |r_ij|),
//   q_6(i)  = sqrt(4 pi / 13 sum_m |q_6m(i)|^2)      (FCC 0.575, HCP 0.485, BCC 0.511;
//     an amorphous packing's value depends on how many neighbours the cut-off takes:
//     about 0.45 for the ~6-8 within 1.2 d of the sheared split-bottom packings)
//   d_6(i, j) = Re sum_m q_6m(i) q_6m(j)* / (|q_6(i)| |q_6(j)|)   in [-1, 1],
// a bond i-j is "connected" when d_6 > 0.7, a particle "solid-like" with >= 7 connected
// bonds (ten Wolde et al.'s thresholds). The solid-like fraction is the measure that
// tells a crystal (nearly all) from an amorphous packing (a few per cent).
#include <cstddef>
#include <vector>

#include "dem/core/particles.hpp"

namespace wetgran::dem::cg {

struct BondOrder {
  std::vector<double> q6;          // per particle; NaN for particles with no neighbour
  std::vector<int> neighbours;     // N_b(i)
  std::vector<int> connectedBonds; // bonds with d_6 > 0.7
  std::vector<char> solidLike;     // connectedBonds >= 7
};

struct BondOrderSettings {
  double cutOff = 0.0;       // neighbour distance [m]; 0: 1.2 mean diameters
  double sectorAngle = 0.0;  // periodic sector about z [rad]; 0 or >= 2 pi: none
};

// Order parameters of the free particles of `p` (wall particles are neighbours of none:
// their lattice would count as order of the packing). Entries of wall particles are NaN/0.
BondOrder bondOrder(const Particles& p, const BondOrderSettings& settings);

}  // namespace wetgran::dem::cg
