// wetgran-fit writes nothing a model refuses and reads no non-physical cell (issue 17
// item 7): a cell with |tau| = 1e300, |tau| < 0, p < 0 or NaN is refused naming the
// file and the cell; a fitted c < 0 (which the muI model refuses at start-up) fails
// unless --clamp-cohesion, which writes c = 0 with a warning; a huge cell table gives
// plots of a few thousand markers, not hundreds of MB of SVG.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <fstream>
#include <sstream>

#include "fitCommand.hpp"
#include "foamDictionaryParser.hpp"
#include "hdf5Fixture.hpp"
#include "rheology/plots/svgPlot.hpp"
#include "rheology/writers/openFoamDictionary.hpp"
#include "syntheticData.hpp"
#include "tempFolder.hpp"

using namespace wetgran::rheology;
using fixtures::slurp;
using fixtures::TempFolder;
using fixtures::wetgranFit;
using fixtures::CommandRun;

namespace {


// One cell of a clean mu(I) table replaced by `tau`, `p` (and the columns made from them).
CellTable withBadCell(double tau, double p) {
  CellTable t = fixtures::muICells({}, 200, 0.01, 5);
  t.tau[17] = tau;
  t.p[17] = p;
  t.mu[17] = tau / p;
  return t;
}

void expectRefused(const CellTable& t, const std::string& command, const std::string& what) {
  TempFolder dir;
  const auto file = dir.path() / "fields.h5";
  fixtures::writeCellTableHdf5(file, t);
  const auto out = dir.path() / "out";
  const CommandRun r = wetgranFit(command + " " + file.string() + " -o " + out.string(), dir.path() / "log");
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(file.string() + ": cell 17"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "flowRule"));
}

}  // namespace

TEST(FitRefusals, AbsurdShearStressIsRefusedNamingTheCell) {
  expectRefused(withBadCell(1e300, 400.0), "friction", "tau = 1e+300 Pa exceeds");
  expectRefused(withBadCell(1e300, 400.0), "muI", "tau = 1e+300 Pa exceeds");
}

TEST(FitRefusals, NegativeShearStressIsRefused) {
  expectRefused(withBadCell(-1e6, 400.0), "muI", "tau = -1e+06 Pa is negative");
  expectRefused(withBadCell(-1e6, 400.0), "friction", "tau = -1e+06 Pa is negative");
}

TEST(FitRefusals, NegativePressureAndNaNAreRefused) {
  expectRefused(withBadCell(100.0, -400.0), "friction", "p = -400 Pa is negative");
  expectRefused(withBadCell(std::nan(""), 400.0), "friction", "is not finite");
}

// A short run: mu(I) whose best c is below 0, which the muI model refuses.
TEST(FitRefusals, NegativeCohesionFailsUnlessClamped) {
  TempFolder dir;
  fixtures::MuILaw law;
  law.c = -40.0;
  const auto file = dir.path() / "fields.h5";
  fixtures::writeCellTableHdf5(file, fixtures::muICells(law, 400, 0.01, 9, 1e-3, 1.0, 200.0, 800.0));
  const std::string common = file.string() + " --min-strain-rate-fraction 0 -o ";
  for (const char* command : {"muI", "friction"}) {
    const auto out = dir.path() / (std::string(command) + "_out");
    const CommandRun refused = wetgranFit(std::string(command) + " " + common + out.string(), dir.path() / "log");
    EXPECT_NE(refused.status, 0) << refused.output;
    EXPECT_NE(refused.output.find("flowRule not written"), std::string::npos) << refused.output;
    EXPECT_NE(refused.output.find("needs c >= 0 [Pa]"), std::string::npos) << refused.output;
    EXPECT_FALSE(std::filesystem::exists(out / "flowRule"));

    const CommandRun clamped = wetgranFit(std::string(command) + " " + common + out.string() + " --clamp-cohesion", dir.path() / "log");
    ASSERT_EQ(clamped.status, 0) << clamped.output;
    EXPECT_NE(clamped.output.find("written as c = 0 (--clamp-cohesion)"), std::string::npos) << clamped.output;
    const auto root = fixtures::parseFoamDictionary(slurp(out / "flowRule"));
    EXPECT_EQ(std::stod(root->dicts.at("muICoeffs")->entries.at("c").back()), 0.0);
  }
}

TEST(FitRefusals, ModelBoundsAreTheFoamSolversOwn) {
  MuICoeffs m;
  m.muS = 0.4; m.mu2 = 0.6; m.I0 = 0.3; m.c = 0.0; m.dP = 1e-3; m.rhoP = 2500;
  EXPECT_TRUE(modelRefusals(m).empty());
  m.mu2 = 0.3;  // mu2 < muS: the friction falls with I
  m.I0 = std::numeric_limits<double>::infinity();
  EXPECT_EQ(modelRefusals(m).size(), 2u);
  GranularPowerLawCoeffs g;
  g.K = -1.0;
  EXPECT_EQ(modelRefusals(g).size(), 1u);
}

// 200 000 cells: every plot holds at most a few thousand markers per series.
TEST(FitRefusals, PlotsOfHugeTablesAreDecimated) {
  TempFolder dir;
  const auto file = dir.path() / "fields.h5";
  fixtures::writeCellTableHdf5(file, fixtures::muICells({}, 200000, 0.01, 3));
  const auto out = dir.path() / "out";
  const CommandRun r = wetgranFit("friction " + file.string() + " --min-strain-rate-fraction 0 -o " + out.string(), dir.path() / "log");
  ASSERT_EQ(r.status, 0) << r.output;
  std::size_t svgs = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(out)) {
    if (entry.path().extension() != ".svg") continue;
    ++svgs;
    EXPECT_LT(std::filesystem::file_size(entry.path()), 2u << 20) << entry.path();
    EXPECT_NE(slurp(entry.path()).find("shown)"), std::string::npos) << "the legend says so: " << entry.path();
  }
  EXPECT_GT(svgs, 0u);
}

TEST(SvgPlotDecimation, AtMostTheLimitPerSeriesAndTheCurveKeepsItsEnd) {
  std::vector<double> x(1000003), y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = y[i] = 1.0 + double(i);
  SvgPlot plot("t", "x", "y", false, false);
  plot.addPoints(x, y, "cells", 0);
  plot.addCurve(x, y, "law", 1);
  const std::string svg = plot.render();
  EXPECT_LT(svg.size(), 1u << 20);
  EXPECT_NE(svg.find("(1 in 501 of 1000003 shown)"), std::string::npos);
}
