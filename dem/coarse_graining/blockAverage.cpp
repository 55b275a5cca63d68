#include "dem/coarse_graining/blockAverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wetgran::dem::cg {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

std::size_t baseBlockCount(std::size_t instants) { return std::min(instants, maxBlocks); }

std::size_t blockOfInstant(std::size_t k, std::size_t instants, std::size_t blocks) {
  if (instants == 0 || blocks == 0) return 0;
  return std::min(k * blocks / instants, blocks - 1);
}

std::size_t mergedBlock(std::size_t b, std::size_t blocks) {
  const std::size_t merged = std::max<std::size_t>(blocks / 2, 1);
  return std::min(b / 2, merged - 1);
}

std::size_t finiteCount(const std::vector<double>& values) {
  return static_cast<std::size_t>(std::count_if(values.begin(), values.end(), [](double v) { return std::isfinite(v); }));
}

double standardErrorOfBlockMeans(const std::vector<double>& values) {
  double sum = 0.0;
  std::size_t n = 0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    sum += v;
    ++n;
  }
  if (n < 2) return nan;
  const double mean = sum / static_cast<double>(n);
  double squares = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) squares += (v - mean) * (v - mean);
  }
  return std::sqrt(squares / (static_cast<double>(n) * static_cast<double>(n - 1)));
}

BlockEstimate plateauOf(const std::vector<BlockingLevel>& levels, double oneSampleVariance) {
  std::vector<BlockingLevel> usable;
  for (const BlockingLevel& l : levels) {
    if (l.blocks >= 2 && std::isfinite(l.standardError)) usable.push_back(l);
  }
  BlockEstimate e{nan, 0, nan};
  if (usable.empty()) return e;
  // The finest level that no coarser level exceeds by more than that level's own
  // statistical error, SE / sqrt(2 (B - 1)) (Flyvbjerg & Petersen 1989, Eq. 28): a rise
  // within the noise is no rise; a rise beyond it, at any coarser level, means the
  // blocks are still shorter than the correlation time.
  std::size_t m = 0;
  const auto risesAfter = [&](std::size_t level) {
    for (std::size_t j = level + 1; j < usable.size(); ++j) {
      const double spread = usable[j].standardError / std::sqrt(2.0 * static_cast<double>(usable[j].blocks - 1));
      if (usable[j].standardError - usable[level].standardError > spread) return true;
    }
    return false;
  };
  while (m + 1 < usable.size() && risesAfter(m)) ++m;
  e.standardError = usable[m].standardError;
  e.blocks = usable[m].blocks;
  e.effectiveSamples = e.standardError > 0.0 ? oneSampleVariance / (e.standardError * e.standardError) : nan;
  return e;
}

BlockEstimate blockAverage(const std::vector<double>& samples) {
  const std::size_t n = samples.size();
  std::size_t blocks = baseBlockCount(n);
  std::vector<double> sums(blocks, 0.0), counts(blocks, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t b = blockOfInstant(k, n, blocks);
    sums[b] += samples[k];
    counts[b] += 1.0;
  }
  std::vector<BlockingLevel> levels;
  while (blocks >= minBlocks) {
    std::vector<double> means(blocks);
    for (std::size_t b = 0; b < blocks; ++b) means[b] = sums[b] / counts[b];
    levels.push_back({finiteCount(means), standardErrorOfBlockMeans(means)});
    const std::size_t merged = blocks / 2;
    std::vector<double> s(merged, 0.0), c(merged, 0.0);
    for (std::size_t b = 0; b < blocks; ++b) {
      s[mergedBlock(b, blocks)] += sums[b];
      c[mergedBlock(b, blocks)] += counts[b];
    }
    sums.swap(s);
    counts.swap(c);
    blocks = merged;
  }
  double mean = 0.0, squares = 0.0;
  for (double x : samples) mean += x / static_cast<double>(n);
  for (double x : samples) squares += (x - mean) * (x - mean);
  const double variance = n > 1 ? squares / static_cast<double>(n - 1) : nan;
  return plateauOf(levels, variance);
}

}  // namespace wetgran::dem::cg
