#pragma once
// The split-bottom ring shear cell (paper Fig. 6, section 3.5): an annulus between the
// inner cylinder r_i and the outer cylinder r_o over a bottom split at r_s. Its walls
// are rough: particles of the mean radius glued with their centres on the wall
// surfaces (cylinders r = r_i and r = r_o, bottom z = 0): on the cylinders in rings
// whose spacing is at most one diameter, so that no free particle can pass; on the
// bottom a random monolayer (roughBottom.hpp). The inner cylinder and the
// bottom r < r_s are static (Mobility::staticWall); the outer cylinder and the bottom
// r > r_s rotate rigidly about z (Mobility::rotatingWall).
//
// For a sector (angle < 360 deg) each ring holds a whole number of particles per
// sector, evenly spaced, so the walls are themselves periodic across the seam.
#include <cstdint>

#include "dem/config/parameters.hpp"
#include "dem/core/particles.hpp"

namespace wetgran::dem {

// Sector angle in radians (2 pi for the full ring).
double sectorAngle(const CellGeometry& cell);

// Appends the glued wall particles up to height `wallHeight`; ids from `nextId` on.
// `seed` draws the random bottom.
void addRoughWalls(const CellGeometry& cell, const MaterialParameters& material, double wallHeight,
                   std::uint64_t seed, Particles& out, std::uint64_t& nextId);

// One ring of glued particles of the mean diameter at radius rho, height z: as many as
// fit touching over the sector, evenly spaced, shifted by half a spacing if `shifted`
// (alternate rings so: a near-hexagonal, seam-periodic pattern).
void addWallRing(double rho, double z, double sectorAngle, const MaterialParameters& material,
                 bool shifted, Mobility mobility, Particles& out, std::uint64_t& nextId);

// Number of free particles that fill the cell to `fillHeight` at packing fraction
// `packing` (volume of the annulus sector between r_i + R and r_o - R).
std::size_t fillParticleCount(const CellGeometry& cell, const MaterialParameters& material,
                              double packing);

// Appends `count` free particles above the bottom: on a jittered lattice or at random
// non-overlapping positions (ProtocolParameters::fill), radii from the material's
// distribution, small random velocities; deterministic for a given seed. Returns the
// height of the highest particle centre.
double addFillParticles(const CellGeometry& cell, const MaterialParameters& material,
                        const ProtocolParameters& protocol, std::size_t count, Particles& out,
                        std::uint64_t& nextId);

// Appends one particle (mass and inertia of a solid sphere from density and radius).
void appendParticle(Particles& out, std::uint64_t id, Mobility mobility, double radius,
                    double density, const Vec3& position);

}  // namespace wetgran::dem
