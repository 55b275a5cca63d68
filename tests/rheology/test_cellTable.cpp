// Readers of the coarse-graining stage's cell table (fields.h5, cells.csv) and the
// point selection with its documented defaults.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "hdf5Fixture.hpp"
#include "rheology/readers/cellTable.hpp"
#include "rheology/fits/pointSelection.hpp"
#include "syntheticData.hpp"
#include "tempFolder.hpp"

using namespace wetgran::rheology;
using fixtures::TempFolder;

namespace {
std::string errorOf(const std::filesystem::path& file) {
  return fixtures::errorOf([&] { readCellTable(file); });
}
using fixtures::contains;

std::string asCsv(const CellTable& t) {
  std::ostringstream s;
  s << "# particleDiameter = 0.002\n# particleDensity = 2000\nr,z,phi,gammadot,tau,p,eta,I,mu,count,flags\n";
  s.precision(17);
  for (std::size_t i = 0; i < t.size(); ++i) {
    s << t.r[i] << ',' << t.z[i] << ',' << t.phi[i] << ',' << t.gammadot[i] << ',' << t.tau[i] << ',' << t.p[i]
      << ',' << t.eta[i] << ',' << t.I[i] << ',' << t.mu[i] << ',' << t.count[i] << ',' << t.flags[i] << '\n';
  }
  return s.str();
}
}  // namespace

TEST(CellTable, Hdf5RoundTrip) {
  TempFolder dir;
  CellTable t = fixtures::muICells({}, 50, 0.01, 41);
  t.flags[3] = wallLayer;
  const auto file = dir.path() / "fields.h5";
  fixtures::writeCellTableHdf5(file, t);
  EXPECT_TRUE(isHdf5File(file));
  const CellTable back = readCellTable(file);
  ASSERT_EQ(back.size(), 50u);
  EXPECT_EQ(back.tau, t.tau);
  EXPECT_EQ(back.I, t.I);
  EXPECT_EQ(back.flags[3], wallLayer);
  EXPECT_DOUBLE_EQ(back.particleDiameter(), 2e-3);
  EXPECT_DOUBLE_EQ(back.particleDensity(), 2000.0);
  EXPECT_EQ(back.runs.at(0).version, "test-fixture");
}

TEST(CellTable, Hdf5ErrorsNameFileAndDataset) {
  TempFolder dir;
  const CellTable t = fixtures::muICells({}, 10, 0.01, 42);
  fixtures::writeCellTableHdf5(dir.path() / "a.h5", t, {"eta", "", true});
  std::string e = errorOf(dir.path() / "a.h5");
  EXPECT_TRUE(contains(e, "a.h5")) << e;
  EXPECT_TRUE(contains(e, "'/cells/eta' is missing")) << e;
  fixtures::writeCellTableHdf5(dir.path() / "b.h5", t, {"", "p", true});
  e = errorOf(dir.path() / "b.h5");
  EXPECT_TRUE(contains(e, "'/cells/p' has 9 entries")) << e;
  fixtures::writeCellTableHdf5(dir.path() / "c.h5", t, {"", "", false});
  const CellTable noMeta = readCellTable(dir.path() / "c.h5");
  try {
    noMeta.particleDiameter();
    ADD_FAILURE();
  } catch (const std::runtime_error& err) {
    EXPECT_TRUE(contains(err.what(), "particleDiameter")) << err.what();
  }
  EXPECT_TRUE(contains(errorOf(dir.path() / "none.h5"), "does not exist"));
}

TEST(CellTable, CsvMatchesHdf5) {
  TempFolder dir;
  const CellTable t = fixtures::muICells({}, 30, 0.01, 43);
  const CellTable back = readCellTable(dir.write("cells.csv", asCsv(t)));
  ASSERT_EQ(back.size(), 30u);
  for (std::size_t i = 0; i < 30; ++i) EXPECT_DOUBLE_EQ(back.tau[i], t.tau[i]);
  EXPECT_DOUBLE_EQ(back.particleDiameter(), 2e-3);
}

TEST(CellTable, CsvErrors) {
  TempFolder dir;
  std::string e = errorOf(dir.write("x.csv", "r,z,phi,gammadot,tau,p,eta,I,mu,count\n1,2,3,4,5,6,7,8,9,10\n"));
  EXPECT_TRUE(contains(e, "column 'flags' is missing")) << e;
  e = errorOf(dir.write("y.csv", "r,z,phi,gammadot,tau[kPa],p,eta,I,mu,count,flags\n1,2,3,4,5,6,7,8,9,10,0\n"));
  EXPECT_TRUE(contains(e, "must be in [Pa]")) << e;
  e = errorOf(dir.write("w.csv", "r,z,phi,gammadot,tau,p,eta,I,mu,count,flags\n1,2,3,4,5,6,7,8,9,10,1.5\n"));
  EXPECT_TRUE(contains(e, "w.csv:2")) << e;
  EXPECT_TRUE(contains(e, "non-negative integer")) << e;
}

TEST(CellTable, SeveralRunsMustAgreeOnTheGrain) {
  CellTable a = fixtures::muICells({}, 5, 0.0, 44), b = fixtures::muICells({}, 7, 0.0, 45);
  b.runs[0].particleDiameter = 1e-3;
  a.append(b);
  EXPECT_EQ(a.size(), 12u);
  EXPECT_EQ(a.run.back(), 1u);
  EXPECT_THROW(a.particleDiameter(), std::runtime_error);
  EXPECT_DOUBLE_EQ(a.particleDensity(), 2000.0);
}

TEST(PointSelection, DefaultsDropFlaggedQuasiStaticAndTensileCells) {
  CellTable t = fixtures::muICells({}, 100, 0.0, 46, 0.05, 0.1, 400.0, 800.0);
  t.flags[0] = wallLayer;
  t.flags[1] = tooFewParticles;
  t.flags[2] = notFinite;
  t.tau[2] = std::nan("");
  t.gammadot[3] = 1e-6;  // creeping
  t.p[4] = -2.0;         // tension
  t.tau[5] = std::nan("");  // not finite but not flagged: still left out, and counted
  SelectionReport report;
  const FlowPoints pts = selectCells(t, {}, report);
  EXPECT_EQ(pts.size(), 94u);
  EXPECT_EQ(report.kept, 94u);
  EXPECT_EQ(report.total, 100u);
  const std::string text = report.describe();
  EXPECT_TRUE(contains(text, "excluded 3: flags")) << text;
  EXPECT_TRUE(contains(text, "excluded 1: quasi-static")) << text;
  EXPECT_TRUE(contains(text, "excluded 1: pressure")) << text;
  EXPECT_TRUE(contains(text, "excluded 1: non-finite")) << text;
}

TEST(PointSelection, EverythingOverridable) {
  CellTable t = fixtures::muICells({}, 100, 0.0, 47);
  t.flags[0] = wallLayer;
  CellSelection keepAll;
  keepAll.excludeFlags = 0;
  keepAll.minStrainRateFraction = 0.0;
  SelectionReport report;
  EXPECT_EQ(selectCells(t, keepAll, report).size(), 100u);
  CellSelection window = keepAll;
  window.pMin = 200.0;
  window.pMax = 400.0;
  const FlowPoints pts = selectCells(t, window, report);
  for (double p : pts.p) {
    EXPECT_GT(p, 200.0);
    EXPECT_LE(p, 400.0);
  }
  CellSelection none = keepAll;
  none.iMin = 10.0;
  EXPECT_THROW(selectCells(t, none, report), std::invalid_argument);
}
