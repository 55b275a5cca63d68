#pragma once
// Block averaging (Flyvbjerg & Petersen 1989, J. Chem. Phys. 91, 461): the standard
// error of a time average over samples that are correlated in time. The N samples are
// grouped into B consecutive blocks; once a block is longer than the correlation time the
// block means are independent and SE^2 = sum_b (x_b - xbar)^2 / (B (B - 1)). Below that
// block length the estimate is too small; repeated blocking (merging neighbouring blocks
// in pairs, halving B) raises it until it levels off at the true value, the plateau.
//
// The window's sampling instants are divided into at most `maxBlocks` base blocks, so
// that the per-cell sums of coarse graining are kept per block (cells x blocks, not
// cells x samples); with the paper's 101 samples a base block holds 3-4 of them, with
// the quick preset's 21 one each. The blocking levels are those with at least
// `minBlocks` blocks: below that the spread of the block means says little.
#include <cstddef>
#include <vector>

namespace wetgran::dem::cg {

inline constexpr std::size_t maxBlocks = 32;
inline constexpr std::size_t minBlocks = 4;

// The number of base blocks for a window of `instants` sampling instants.
std::size_t baseBlockCount(std::size_t instants);
// The base block of sampling instant k (0 ... instants - 1): consecutive instants, the
// blocks' lengths differ by at most one.
std::size_t blockOfInstant(std::size_t k, std::size_t instants, std::size_t blocks);
// One blocking step: block b of `blocks` goes into block mergedBlock(b, blocks) of
// blocks / 2 (pairs of neighbours; an odd last block joins the last pair).
std::size_t mergedBlock(std::size_t b, std::size_t blocks);

// Standard error of the mean of independent block values: sqrt(sum (x_b - xbar)^2 /
// (B (B - 1))) over the finite values; NaN for fewer than two.
double standardErrorOfBlockMeans(const std::vector<double>& values);
// How many of `values` are finite.
std::size_t finiteCount(const std::vector<double>& values);

// The standard error at one blocking level (finest first).
struct BlockingLevel {
  std::size_t blocks = 0;  // finite block values at this level
  double standardError = 0.0;
};

struct BlockEstimate {
  double standardError;     // at the plateau; NaN if no level has two finite blocks
  std::size_t blocks = 0;   // the level chosen: its number of blocks
  double effectiveSamples;  // N_eff = (variance of one sample) / SE^2
};

// The plateau (Flyvbjerg & Petersen's criterion with its error bar): the finest level m
// that no coarser level j exceeds by more than j's own statistical error,
// SE_j - SE_m <= SE_j / sqrt(2 (B_j - 1)); still rising at the coarsest level: the
// coarsest. `oneSampleVariance` gives N_eff.
BlockEstimate plateauOf(const std::vector<BlockingLevel>& levels, double oneSampleVariance);

// The whole method on one series of samples (equally spaced in time).
BlockEstimate blockAverage(const std::vector<double>& samples);

}  // namespace wetgran::dem::cg
