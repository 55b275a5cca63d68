#pragma once
// Contacts of free particles with the planar walls (dem/geometry/planarWall.hpp): which
// particles are near a wall (found at each list rebuild), and the wall's force on one,
// with the normal and tangential laws of a particle pair (Eq. 8-10) against a body of
// infinite mass and radius.
#include <vector>

#include "dem/core/particles.hpp"
#include "dem/geometry/planarWall.hpp"
#include "dem/interaction/contactLaws.hpp"
#include "dem/neighbour/contactHistory.hpp"

namespace wetgran::dem {

// Free particles within R + skin of a wall at the positions `reference`; springs zero.
WallContactList findWallContacts(const Particles& p, const std::vector<Vec3>& reference,
                                 const std::vector<PlanarWall>& walls, double skin);

// Adds the force and torque of wall contact k to its particle; updates its spring.
void addWallForce(Particles& p, WallContactList& contacts, std::size_t k,
                  const std::vector<PlanarWall>& walls, const ContactParameters& c, double dt);

}  // namespace wetgran::dem
