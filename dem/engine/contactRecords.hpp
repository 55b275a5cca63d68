#pragma once
// The interacting pairs at this instant as coarse graining reads them (ContactRecord,
// dem/core/snapshot.hpp): contacts and intact bridges, forces from the same law
// functions as the pair kernel, evaluated at the current positions, velocities and
// springs (which the last step left consistent with the Coulomb limit, Eq. 10).
#include <vector>

#include "dem/core/particles.hpp"
#include "dem/core/snapshot.hpp"
#include "dem/interaction/pairForceKernel.hpp"
#include "dem/neighbour/contactHistory.hpp"
#include "dem/neighbour/neighbourList.hpp"

namespace wetgran::dem {

// Indices are the particles' current slots.
std::vector<ContactRecord> contactRecords(const Particles& p, const NeighbourList& list,
                                          const PairHistoryArrays& histories,
                                          const ImageTable& images, const PairLaw& law);

// Listed pairs with delta > 0 (wall particles included).
std::size_t touchingPairCount(const Particles& p, const NeighbourList& list, const ImageTable& images);

}  // namespace wetgran::dem
