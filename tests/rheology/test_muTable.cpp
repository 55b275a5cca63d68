// The mu(I, p) table: bin means reproduce the law they were sampled from; sparse
// bins are filled along their row and marked.
#include <gtest/gtest.h>

#include <cmath>

#include "rheology/fits/muOfI.hpp"
#include "rheology/fits/muTable.hpp"
#include "syntheticData.hpp"

using namespace wetgran::rheology;

using fixtures::grid;

TEST(MuTable, BinMeansFollowTheLaw) {
  fixtures::MuILaw law;
  law.c = 0.0;  // then mu = |tau|/p = mu(I) exactly, whatever p
  const FlowPoints pts = allCells(fixtures::muICells(law, 6000, 0.0, 61, 1e-3, 0.5, 50.0, 800.0));
  const MuTable t = binMuTable(pts, grid(12, 3));
  ASSERT_EQ(t.I.size(), 12u);
  ASSERT_EQ(t.p.size(), 3u);
  for (Eigen::Index a = 0; a < t.mu.rows(); ++a) {
    for (Eigen::Index b = 0; b < t.mu.cols(); ++b) {
      EXPECT_FALSE(t.filled(a, b));
      EXPECT_NEAR(t.mu(a, b), muOfI(t.I[b], law.muS, law.mu2, law.I0), 0.01) << a << "," << b;
    }
  }
  EXPECT_EQ(t.count.sum(), 6000);
  EXPECT_DOUBLE_EQ(t.p.front(), 0.5 * (t.pEdges[0] + t.pEdges[1]));  // bin centre
  EXPECT_DOUBLE_EQ(t.I.front(), std::sqrt(t.iEdges[0] * t.iEdges[1]));  // geometric centre
}

TEST(MuTable, SparseBinsAreFilledAlongTheRow) {
  // Cells only at two I values: the bins between are interpolated in ln I.
  FlowPoints pts;
  for (int k = 0; k < 10; ++k) {
    for (double I : {1e-3, 1e-1}) {
      pts.I.push_back(I);
      pts.p.push_back(100.0 + k);
      pts.tau.push_back((I < 1e-2 ? 0.3 : 0.5) * (100.0 + k));
      pts.gammadot.push_back(1.0);
      pts.eta.push_back(1.0);
      pts.series.push_back(0);
    }
  }
  const MuTable t = binMuTable(pts, grid(4, 1));
  ASSERT_EQ(t.mu.rows(), 1);
  EXPECT_FALSE(t.filled(0, 0));
  EXPECT_TRUE(t.filled(0, 1));
  EXPECT_TRUE(t.filled(0, 2));
  EXPECT_FALSE(t.filled(0, 3));
  EXPECT_NEAR(t.mu(0, 0), 0.3, 1e-12);
  EXPECT_NEAR(t.mu(0, 1), 0.3 + 0.2 / 3.0, 1e-12);
  EXPECT_NEAR(t.mu(0, 3), 0.5, 1e-12);
}

TEST(MuTable, BadOptionsAndInput) {
  const FlowPoints pts = allCells(fixtures::muICells({}, 50, 0.0, 62));
  EXPECT_THROW(binMuTable(pts, grid(1, 3)), std::invalid_argument);
  MuTableOptions crowded = grid(4, 2);
  crowded.minCount = 1000;
  EXPECT_THROW(binMuTable(pts, crowded), std::invalid_argument);
  FlowPoints bad = pts;
  bad.p[0] = -1.0;
  EXPECT_THROW(binMuTable(bad, {}), std::invalid_argument);
}

TEST(MuTable, WarnsWhereMuFallsWithI) {
  // At fixed p, tau = mu p falls with the strain rate where mu falls with I: the local
  // alpha = 1 - dln(mu)/dln(I) is > 1 (as a power law's, paper Eq. 2).
  MuTable t;
  t.I = {1e-3, 1e-2, 1e-1};
  t.p = {1000, 2000};
  t.mu.resize(2, 3);
  t.mu << 0.40, 0.45, 0.50,   // rises: well-posed
          0.40, 0.44, 0.22;   // halves over a decade of I: alpha = 1 + ln 2 / ln 10
  const std::vector<std::string> w = muTableWarnings(t);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("falls with I in 1 of 4 steps"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("p = 2000 Pa"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("local alpha = 1 - dln(mu)/dln(I) = 1.301"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("ill-posed"), std::string::npos) << w[0];
  t.mu(1, 2) = 0.5;
  EXPECT_TRUE(muTableWarnings(t).empty());
  // The law's own table (mu rises with I) gives none.
  fixtures::MuILaw law;
  law.c = 0.0;  // mu = mu(I) exactly; with c, the bins' mean c/p scatters
  const MuTable lawTable = binMuTable(allCells(fixtures::muICells(law, 3000, 0.0, 62, 1e-3, 0.5, 50.0, 800.0)), grid(8, 2));
  const std::vector<std::string> none = muTableWarnings(lawTable);
  EXPECT_TRUE(none.empty()) << none.front();
}
