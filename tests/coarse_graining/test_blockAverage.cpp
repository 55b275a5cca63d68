// Block averaging (Flyvbjerg & Petersen 1989) against closed forms: an AR(1) series
// x_k = rho x_(k-1) + sqrt(1 - rho^2) e_k of unit variance has the standard error of its
// mean sqrt((1 + rho) / ((1 - rho) N)) for N >> 1/(1 - rho), larger than the naive
// s / sqrt(N) by sqrt((1 + rho) / (1 - rho)); white noise has N_eff = N.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "dem/coarse_graining/blockAverage.hpp"

namespace wetgran::dem::cg {
namespace {

std::vector<double> ar1(std::size_t n, double rho, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<double> x(n);
  x[0] = normal(rng);
  for (std::size_t k = 1; k < n; ++k) x[k] = rho * x[k - 1] + std::sqrt(1.0 - rho * rho) * normal(rng);
  return x;
}

double closedForm(std::size_t n, double rho) { return std::sqrt((1.0 + rho) / ((1.0 - rho) * double(n))); }

double naiveStandardError(const std::vector<double>& x) {
  double mean = 0.0, squares = 0.0;
  for (double v : x) mean += v / double(x.size());
  for (double v : x) squares += (v - mean) * (v - mean);
  return std::sqrt(squares / double(x.size() - 1) / double(x.size()));
}

TEST(BlockAverage, BlocksAreConsecutiveAndMergeInPairs) {
  // The paper's 101 samples in 32 base blocks of 3 or 4, in time order.
  EXPECT_EQ(baseBlockCount(101), 32u);
  EXPECT_EQ(baseBlockCount(21), 21u);
  std::vector<std::size_t> length(32, 0);
  std::size_t previous = 0;
  for (std::size_t k = 0; k < 101; ++k) {
    const std::size_t b = blockOfInstant(k, 101, 32);
    EXPECT_GE(b, previous);
    previous = b;
    ++length[b];
  }
  for (std::size_t l : length) EXPECT_TRUE(l == 3 || l == 4) << l;
  // 21 blocks become 10: pairs, the odd last one joins the last pair.
  EXPECT_EQ(mergedBlock(0, 21), 0u);
  EXPECT_EQ(mergedBlock(19, 21), 9u);
  EXPECT_EQ(mergedBlock(20, 21), 9u);
}

TEST(BlockAverage, Ar1StandardErrorIsTheClosedFormAndTheNaiveOneIsTooSmall) {
  for (const double rho : {0.5, 0.8, 0.9}) {
    const std::size_t n = 4096;
    const double truth = closedForm(n, rho);
    double meanRatio = 0.0, meanNaive = 0.0;
    int within = 0;
    const int seeds = 20;
    for (int seed = 1; seed <= seeds; ++seed) {
      const std::vector<double> x = ar1(n, rho, static_cast<unsigned>(seed));
      const BlockEstimate e = blockAverage(x);
      const double ratio = e.standardError / truth;
      meanRatio += ratio / seeds;
      meanNaive += naiveStandardError(x) / truth / seeds;
      within += std::abs(ratio - 1.0) < 0.2;
    }
    std::cout << "AR(1) rho = " << rho << ", 4096 samples, mean over 20 series: SE / closed form = " << meanRatio
              << ", naive / closed form = " << meanNaive << " (expected " << std::sqrt((1.0 - rho) / (1.0 + rho)) << ")\n";
    EXPECT_NEAR(meanRatio, 1.0, 0.1) << "rho " << rho;
    EXPECT_GE(within, 17) << "rho " << rho << ": fewer than 17 of 20 series within 20 %";
    // The naive error misses the correlation by the known factor.
    EXPECT_NEAR(meanNaive, std::sqrt((1.0 - rho) / (1.0 + rho)), 0.03) << "rho " << rho;
  }
}

TEST(BlockAverage, BlockingClimbsTowardsThePlateauWhereBaseBlocksAreTooShort) {
  // 512 samples in 32 base blocks of 16: at rho = 0.9 (correlation time
  // (1 + rho)/(1 - rho) = 19 samples, the window ~ 27 of them) the base level alone
  // underestimates by ~30 %; blocking raises it, though with only 3 doublings the
  // plateau is not reached: the estimate stays ~20 % low (docs/coarse-graining.md).
  const std::size_t n = 512;
  const double rho = 0.9, truth = closedForm(n, rho);
  double meanRatio = 0.0, meanBase = 0.0;
  const int seeds = 40;
  for (int seed = 1; seed <= seeds; ++seed) {
    const std::vector<double> x = ar1(n, rho, static_cast<unsigned>(100 + seed));
    const BlockEstimate e = blockAverage(x);
    meanRatio += e.standardError / truth / seeds;
    std::vector<double> means(32, 0.0);
    for (std::size_t k = 0; k < n; ++k) means[k / 16] += x[k] / 16.0;
    meanBase += standardErrorOfBlockMeans(means) / truth / seeds;
  }
  std::cout << "AR(1) rho = 0.9, 512 samples, mean over 40 series: SE / closed form = " << meanRatio
            << " (base blocks alone " << meanBase << ")\n";
  EXPECT_LT(meanBase, 0.8);                // the base blocks alone: too small
  EXPECT_GT(meanRatio, meanBase + 0.05);   // blocking raises it
  EXPECT_NEAR(meanRatio, 1.0, 0.25);
}

TEST(BlockAverage, WhiteNoiseHasAsManyEffectiveSamplesAsSamples) {
  for (const std::size_t n : {32u, 4096u}) {
    std::vector<double> ratios;
    for (int seed = 1; seed <= 21; ++seed) {
      const BlockEstimate e = blockAverage(ar1(n, 0.0, static_cast<unsigned>(200 + seed)));
      ratios.push_back(e.effectiveSamples / double(n));
    }
    std::sort(ratios.begin(), ratios.end());
    std::cout << "white noise, " << n << " samples: median N_eff / N over 21 series = " << ratios[10] << "\n";
    EXPECT_NEAR(ratios[10], 1.0, 0.2) << n << " samples: median N_eff / N";
  }
  // One sample per base block and the base level chosen: N_eff = N exactly.
  const BlockEstimate e = blockAverage({1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0});
  EXPECT_EQ(e.blocks, 8u);
  EXPECT_NEAR(e.effectiveSamples, 8.0, 1e-12);
}

TEST(BlockAverage, TooFewSamplesGiveNoError) {
  EXPECT_TRUE(std::isnan(blockAverage({1.0, 2.0, 3.0}).standardError));
  EXPECT_TRUE(std::isnan(standardErrorOfBlockMeans({1.0, NAN})));
  EXPECT_NEAR(standardErrorOfBlockMeans({1.0, NAN, 3.0}), 1.0, 1e-15);
}

}  // namespace
}  // namespace wetgran::dem::cg
