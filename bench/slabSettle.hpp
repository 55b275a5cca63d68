#pragma once
// When LIGGGHTS is not installed the benchmark still needs the settled slab: wetgran
// makes it from the same in.settle (box, particle count, insertion region and velocity,
// contact law, time step, settle and relax step counts, viscous drag while settling).
#include <iosfwd>
#include <string>

namespace wetgran::bench {

// Settles the slab and writes it as a LIGGGHTS data file to `dataPath`; returns a
// one-line description of what was done (for the benchmark's output).
std::string settleSlabWithWetgran(const std::string& inSettlePath, const std::string& dataPath,
                                  std::ostream& progress);

}  // namespace wetgran::bench
