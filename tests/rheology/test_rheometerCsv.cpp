// The rheometer CSV reader: accepted dialects, and a clear error (file, line,
// column) for every kind of bad input.
#include <gtest/gtest.h>

#include "rheology/readers/rheometerCsv.hpp"
#include "tempFolder.hpp"

using namespace wetgran::rheology;
using fixtures::TempFolder;

namespace {
// Runs the reader and returns its error message ("" if it accepted the file).
std::string errorOf(const std::filesystem::path& file) {
  return fixtures::errorOf([&] { readRheometerCsv(file); });
}
using fixtures::contains;
}  // namespace

TEST(RheometerCsv, CommaFileWithComments) {
  TempFolder dir;
  const auto file = dir.write("a.csv",
                              "# F35 + resin, run 3\n"
                              "gammadot_g[1/s],tau_g[Pa],p_e[Pa]\n"
                              "0.4,1900,4000\n"
                              "# repeated point\n"
                              "1.0,2100,4000\n"
                              "10,2600,8000\n\n\n");  // trailing blank lines are fine
  const RheometerData d = readRheometerCsv(file);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_DOUBLE_EQ(d.eta[0], 1900 / 0.4);  // Eq. 1
  EXPECT_EQ(d.line[1], 5u);
  const auto levels = groupByPressure(d, 0.05);
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_EQ(levels[0].rows.size(), 2u);
  EXPECT_DOUBLE_EQ(levels[1].pe, 8000);
}

TEST(RheometerCsv, SemicolonFileWithDecimalCommaAndKiloPascal) {
  TempFolder dir;
  const auto file = dir.write("b.csv",
                              "gammadot_g[s^-1];eta_g[Pa s];p_e[kPa]\r\n"
                              "0,4;4826,5;4\r\n"
                              "2,5;1200;4,02\r\n");
  const RheometerData d = readRheometerCsv(file);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_DOUBLE_EQ(d.gammadot[0], 0.4);
  EXPECT_DOUBLE_EQ(d.eta[0], 4826.5);
  EXPECT_DOUBLE_EQ(d.pe[1], 4020.0);
  EXPECT_DOUBLE_EQ(d.tau[1], 1200.0 * 2.5);
  EXPECT_EQ(groupByPressure(d, 0.05).size(), 1u);  // 4.00 and 4.02 kPa: one level
}

TEST(RheometerCsv, BothStressAndViscosityMustAgree) {
  TempFolder dir;
  EXPECT_EQ(errorOf(dir.write("ok.csv", "gammadot_g[1/s],tau_g[Pa],eta_g[Pa*s],p_e[Pa]\n2,100,50,4000\n")), "");
  const std::string e = errorOf(dir.write("bad.csv", "gammadot_g[1/s],tau_g[Pa],eta_g[Pa*s],p_e[Pa]\n2,100,70,4000\n"));
  EXPECT_TRUE(contains(e, "bad.csv:2")) << e;
  EXPECT_TRUE(contains(e, "Eq. 1")) << e;
}

TEST(RheometerCsv, BadHeaders) {
  TempFolder dir;
  std::string e = errorOf(dir.write("h1.csv", "shear_rate[1/s],tau_g[Pa],p_e[Pa]\n1,2,3\n"));
  EXPECT_TRUE(contains(e, "h1.csv:1")) << e;
  EXPECT_TRUE(contains(e, "unknown column 'shear_rate[1/s]'")) << e;
  e = errorOf(dir.write("h2.csv", "gammadot_g,tau_g[Pa],p_e[Pa]\n1,2,3\n"));
  EXPECT_TRUE(contains(e, "needs its unit")) << e;
  e = errorOf(dir.write("h3.csv", "gammadot_g[1/s],tau_g[Pa]\n1,2\n"));
  EXPECT_TRUE(contains(e, "'p_e[Pa]' is missing")) << e;
  e = errorOf(dir.write("h4.csv", "gammadot_g[1/s],p_e[Pa]\n1,2\n"));
  EXPECT_TRUE(contains(e, "neither")) << e;
  e = errorOf(dir.write("h5.csv", "gammadot_g[1/s],tau_g[Pa],tau_g[Pa],p_e[Pa]\n1,2,2,3\n"));
  EXPECT_TRUE(contains(e, "appears twice")) << e;
  e = errorOf(dir.write("h6.csv", "gammadot_g[1/s,tau_g[Pa],p_e[Pa]\n1,2,3\n"));
  EXPECT_FALSE(e.empty());
  e = errorOf(dir.write("h7.csv", "# only a comment\n\n"));
  EXPECT_TRUE(contains(e, "no header")) << e;
  e = errorOf(dir.write("h8.csv", "gammadot_g[1/s],tau_g[Pa],p_e[Pa]\n"));
  EXPECT_TRUE(contains(e, "no data rows")) << e;
}

TEST(RheometerCsv, WrongUnits) {
  TempFolder dir;
  std::string e = errorOf(dir.write("u1.csv", "gammadot_g[rpm],tau_g[Pa],p_e[Pa]\n1,2,3\n"));
  EXPECT_TRUE(contains(e, "unit [rpm]")) << e;
  EXPECT_TRUE(contains(e, "[1/s]")) << e;
  e = errorOf(dir.write("u2.csv", "gammadot_g[1/s],tau_g[bar],p_e[Pa]\n1,2,3\n"));
  EXPECT_TRUE(contains(e, "'tau_g' has unit [bar]")) << e;
  e = errorOf(dir.write("u3.csv", "gammadot_g[1/s],eta_g[Pa],p_e[Pa]\n1,2,3\n"));  // a stress unit for eta
  EXPECT_TRUE(contains(e, "'eta_g' has unit [Pa]")) << e;
}

TEST(RheometerCsv, EmptyLineBetweenRowsIsAnError) {
  TempFolder dir;
  const std::string e = errorOf(dir.write("e.csv", "gammadot_g[1/s],tau_g[Pa],p_e[Pa]\n1,2,3\n\n4,5,6\n"));
  EXPECT_TRUE(contains(e, "e.csv:3")) << e;
  EXPECT_TRUE(contains(e, "empty line")) << e;
}

TEST(RheometerCsv, MixedDelimitersAreAnError) {
  TempFolder dir;
  std::string e = errorOf(dir.write("m1.csv", "gammadot_g[1/s],tau_g[Pa];p_e[Pa]\n1,2,3\n"));
  EXPECT_TRUE(contains(e, "mixes ',' and ';'")) << e;
  e = errorOf(dir.write("m2.csv", "gammadot_g[1/s],tau_g[Pa],p_e[Pa]\n1,2,3\n1;2;3\n"));
  EXPECT_TRUE(contains(e, "m2.csv:3")) << e;
  e = errorOf(dir.write("m3.csv", "gammadot_g[1/s];tau_g[Pa];p_e[Pa]\n1,5;2.5;3\n"));
  EXPECT_TRUE(contains(e, "mixes decimal points and decimal commas")) << e;
}

TEST(RheometerCsv, MalformedRowsNameTheirLine) {
  TempFolder dir;
  std::string e = errorOf(dir.write("r1.csv", "gammadot_g[1/s],tau_g[Pa],p_e[Pa]\n1,2,3\n1,2\n"));
  EXPECT_TRUE(contains(e, "r1.csv:3")) << e;
  EXPECT_TRUE(contains(e, "2 fields")) << e;
  e = errorOf(dir.write("r2.csv", "gammadot_g[1/s],tau_g[Pa],p_e[Pa]\n1,abc,3\n"));
  EXPECT_TRUE(contains(e, "r2.csv:2")) << e;
  EXPECT_TRUE(contains(e, "'abc' is not a number")) << e;
  e = errorOf(dir.write("r3.csv", "gammadot_g[1/s],tau_g[Pa],p_e[Pa]\n1,2,-3\n"));
  EXPECT_TRUE(contains(e, "external pressure must be >= 0")) << e;
  EXPECT_EQ(errorOf(dir.write("r3b.csv", "gammadot_g[1/s],tau_g[Pa],p_e[Pa]\n1,2,0\n")), "");  // no load: allowed
  e = errorOf(dir.write("r4.csv", "gammadot_g[1/s],tau_g[Pa],p_e[Pa]\nnan,2,3\n"));
  EXPECT_TRUE(contains(e, "not finite")) << e;
  e = errorOf(dir.write("r5.csv", "gammadot_g[1/s],tau_g[Pa],p_e[Pa]\n0,2,3\n"));
  EXPECT_TRUE(contains(e, "shear rate must be > 0")) << e;
  e = errorOf(dir.write("r6.csv", "gammadot_g[1/s],tau_g[Pa],p_e[Pa]\n1,,3\n"));
  EXPECT_TRUE(contains(e, "empty field")) << e;
}

TEST(RheometerCsv, GarbageFiles) {
  TempFolder dir;
  // The HDF5 signature, two NULs and text: 18 bytes (a length of 20 read past the
  // literal, found by the ASan build, scripts/sanitizers.sh).
  const char binary[] = "\x89HDF\r\n\x1a\n\0\0\x01garbage";
  std::string e = errorOf(dir.write("g1.csv", std::string(binary, sizeof binary - 1)));
  EXPECT_TRUE(contains(e, "not a text CSV file")) << e;
  e = errorOf(dir.write("g2.csv", "Lorem ipsum dolor sit amet\nconsectetur adipiscing elit\n"));
  EXPECT_TRUE(contains(e, "unknown column")) << e;
  e = errorOf(dir.path() / "missing.csv");
  EXPECT_TRUE(contains(e, "cannot open")) << e;
  EXPECT_FALSE(looksLikeRheometerCsv(dir.write("g3.csv", "r,z,phi\n1,2,3\n")));
}
