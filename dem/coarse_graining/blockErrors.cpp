#include "dem/coarse_graining/blockErrors.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "dem/coarse_graining/blockAverage.hpp"
#include "dem/coarse_graining/fields.hpp"

namespace wetgran::dem::cg {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The fields that get an error, in the order of `errorOf`.
enum Field { kTau, kP, kGammadot, kMu, kOmega, kFields };

const std::vector<double>& valuesOf(const Fields& f, int k) {
  const std::vector<double>* v[kFields] = {&f.tau, &f.p, &f.gammadot, &f.mu, &f.omega};
  return *v[k];
}

std::vector<double>& errorOf(FieldErrors& e, int k) {
  std::vector<double>* v[kFields] = {&e.tau, &e.p, &e.gammadot, &e.mu, &e.omega};
  return *v[k];
}

// Appends, for every field and cell, the standard error over the blocks of one level.
void addLevel(const std::vector<CellSums>& blocks, const std::vector<std::size_t>& samples,
              const CylindricalGrid& grid, const RunConfig& config, std::vector<std::vector<BlockingLevel>>& levels) {
  const std::size_t n = grid.size(), count = blocks.size();
  std::vector<double> values(kFields * n * count);  // [field][cell][block]
  for (std::size_t b = 0; b < count; ++b) {
    const Fields f = deriveCellFields(blocks[b], samples[b], grid, config);
    for (int k = 0; k < kFields; ++k)
      for (std::size_t c = 0; c < n; ++c) values[(k * n + c) * count + b] = valuesOf(f, k)[c];
  }
  std::vector<double> cell(count);
  for (std::size_t kc = 0; kc < kFields * n; ++kc) {
    cell.assign(values.begin() + static_cast<std::ptrdiff_t>(kc * count),
                values.begin() + static_cast<std::ptrdiff_t>((kc + 1) * count));
    levels[kc].push_back({finiteCount(cell), standardErrorOfBlockMeans(cell)});
  }
}
}  // namespace

FieldErrors blockErrors(const std::vector<CellSums>& blocks, const std::vector<std::size_t>& blockSamples,
                        const CylindricalGrid& grid, const RunConfig& config) {
  if (blocks.size() != blockSamples.size()) throw std::invalid_argument("coarse graining: block sums and counts differ");
  const std::size_t n = grid.size();
  FieldErrors e;
  e.blocks = blocks.size();
  for (int k = 0; k < kFields; ++k) errorOf(e, k).assign(n, nan);
  e.tauEffectiveSamples.assign(n, nan);
  e.omegaEffectiveSamples.assign(n, nan);
  if (blocks.size() < minBlocks) return e;

  std::vector<std::vector<BlockingLevel>> levels(kFields * n);
  addLevel(blocks, blockSamples, grid, config, levels);
  // Blocking steps: neighbouring blocks merged in pairs, their sums added.
  std::vector<CellSums> current;
  std::vector<std::size_t> samples;
  for (const std::vector<CellSums>* from = &blocks; from->size() / 2 >= minBlocks; from = &current) {
    const std::size_t count = from->size();
    std::vector<CellSums> merged(count / 2, CellSums(n));
    std::vector<std::size_t> mergedSamples(count / 2, 0);
    const std::vector<std::size_t>& fromSamples = from == &blocks ? blockSamples : samples;
    for (std::size_t b = 0; b < count; ++b) {
      merged[mergedBlock(b, count)].add((*from)[b]);
      mergedSamples[mergedBlock(b, count)] += fromSamples[b];
    }
    current.swap(merged);
    samples.swap(mergedSamples);
    addLevel(current, samples, grid, config, levels);
  }

  const double total = static_cast<double>(std::accumulate(blockSamples.begin(), blockSamples.end(), std::size_t{0}));
  for (int k = 0; k < kFields; ++k) {
    for (std::size_t c = 0; c < n; ++c) {
      const std::vector<BlockingLevel>& l = levels[k * n + c];
      // The variance of one sample from the base blocks (exact when they are single samples).
      const double se0 = l.front().standardError;
      const BlockEstimate est = plateauOf(l, total * se0 * se0);
      errorOf(e, k)[c] = est.standardError;
      if (k == kTau) e.tauEffectiveSamples[c] = est.effectiveSamples;
      if (k == kOmega) e.omegaEffectiveSamples[c] = est.effectiveSamples;
    }
  }
  return e;
}

}  // namespace wetgran::dem::cg
