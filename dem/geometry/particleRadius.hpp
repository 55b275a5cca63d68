#pragma once
// Particle radii: monodisperse by default (paper section 3.5), optionally uniform in
// [R (1 - p), R (1 + p)] or log-normal with sigma = p for ln R and the same mean R
// (MaterialParameters::polydispersity), cut to [R/2, 2R] so the neighbour grid and the
// time step stay bounded.
#include <random>
#include <vector>

#include "dem/config/parameters.hpp"

namespace wetgran::dem {

std::vector<double> drawRadii(const MaterialParameters& material, std::size_t count,
                              std::mt19937_64& rng);

// <R^3> of the distribution (for the number of particles that fill a volume).
double meanCubedRadius(const MaterialParameters& material);

// Smallest radius the distribution can give (for the time step before drawing).
double smallestRadius(const MaterialParameters& material);

// Largest radius the distribution can give (for the configuration's checks of the
// cell's gap and sector before drawing, dem/config/configRules).
double largestRadius(const MaterialParameters& material);

}  // namespace wetgran::dem
