#pragma once
// Time-series errors of the coarse-grained fields (issue 10 item 5): per cell, the
// standard error of the time average of |tau|, p, gammadot, mu and omega by block
// averaging (blockAverage.hpp), and the effective number of independent samples.
//
// A block's fields are those of Eq. 13-20 from the block's own sums (deriveCellFields),
// so a ratio of averages (omega = angular momentum / mass, mu = |tau| / p, gammadot from
// the block's omega) is evaluated per block as a ratio of block means, and its error is
// the spread of these block values: no linearised propagation is needed, and |tau|, a
// norm, is treated the same way. Levels: the base blocks, then merged in pairs
// (blockAverage.hpp: mergedBlock) while at least minBlocks remain; each field of each cell
// takes its own plateau (plateauOf). N_eff = N SE_0^2 / SE^2 with SE_0 the error at the
// base blocks: the variance of one sample over SE^2 when a base block is one sample
// (up to maxBlocks samples in the window), otherwise an upper bound (correlation inside a
// base block is not seen).
//
// Cells are also correlated in space (a smooth kernel shares a particle between
// neighbouring cells; neighbouring cells see the same flow), which these errors do not
// describe: docs/coarse-graining.md, "Time-series errors".
#include <cstddef>
#include <vector>

#include "dem/coarse_graining/cellSums.hpp"
#include "dem/coarse_graining/cylindricalGrid.hpp"
#include "dem/config/parameters.hpp"

namespace wetgran::dem::cg {

struct FieldErrors {
  std::size_t blocks = 0;  // base blocks the samples were grouped into; 0: no errors
  // Per cell, in the grid's order; NaN where an error cannot be estimated (fewer than
  // minBlocks blocks, or fewer than two blocks with a finite value).
  std::vector<double> tau, p, gammadot, mu, omega;  // standard errors, units of the field
  std::vector<double> tauEffectiveSamples, omegaEffectiveSamples;  // N_eff of |tau| and of omega
  bool empty() const { return tau.empty(); }
};

// `blocks`: the sums of each base block in time order, `blockSamples` their numbers of
// samples (each >= 1). Returns NaN errors for every cell if there are fewer than minBlocks.
FieldErrors blockErrors(const std::vector<CellSums>& blocks, const std::vector<std::size_t>& blockSamples,
                        const CylindricalGrid& grid, const RunConfig& config);

}  // namespace wetgran::dem::cg
