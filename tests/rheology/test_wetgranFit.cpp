// The wetgran-fit command end to end: inputs -> flowRule, JSON, report; and errors
// that name the file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fitCommand.hpp"
#include "foamDictionaryParser.hpp"
#include "hdf5Fixture.hpp"
#include "rheology/writers/flowRuleJson.hpp"
#include "syntheticData.hpp"
#include "tempFolder.hpp"

using namespace wetgran::rheology;
using fixtures::CommandRun;
using fixtures::slurp;
using fixtures::TempFolder;
using fixtures::wetgranFit;

namespace {
std::string sourceDir() {
  const char* dir = std::getenv("WETGRAN_SOURCE_DIR");
  return dir ? dir : ".";
}
}  // namespace

TEST(WetgranFit, MuIFromFieldsFile) {
  TempFolder dir;
  CellTable t = fixtures::muICells({}, 800, 0.01, 71);
  t.flags[0] = wallLayer;
  t.tau[0] = 1e6;  // a wall cell far off the law: must not spoil the fit
  fixtures::writeCellTableHdf5(dir.path() / "fields.h5", t);
  const auto out = dir.path() / "out";
  const CommandRun r = wetgranFit("muI " + (dir.path() / "fields.h5").string() + " --min-strain-rate-fraction 0 -o " + out.string(), dir.path() / "log");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("excluded 1: flags"), std::string::npos) << r.output;
  const auto root = fixtures::parseFoamDictionary(slurp(out / "flowRule"));
  const auto& m = *root->dicts.at("muICoeffs");
  EXPECT_NEAR(std::stod(m.entries.at("muS")[0]), 0.38, 0.02 * 0.38);
  EXPECT_NEAR(std::stod(m.entries.at("dP").back()), 2e-3, 1e-12);
  EXPECT_NEAR(std::stod(m.entries.at("rhoP").back()), 2000.0, 1e-9);
  EXPECT_EQ(m.entries.at("strainRateFactor"), std::vector<std::string>{"0.5"});  // DEM cells
  const auto j = nlohmann::json::parse(slurp(out / "flowRule.json"));
  EXPECT_EQ(j["fits"][0]["law"], "muI");
  EXPECT_EQ(j["fits"][0]["points"], 799);
  for (const char* f : {"report.md", "mu_I.svg", "tau_p.svg", "eta_I.svg"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  EXPECT_NE(slurp(out / "mu_I.svg").find("<svg"), std::string::npos);
}

TEST(WetgranFit, SeveralRunsAndAnUnphysicalCohesion) {
  TempFolder dir;
  fixtures::MuILaw law;
  law.c = -3.0;  // tension-like offset: the fit finds it; the muI model refuses c < 0
  fixtures::writeCellTableHdf5(dir.path() / "a.h5", fixtures::muICells(law, 300, 0.01, 74));
  fixtures::writeCellTableHdf5(dir.path() / "b.h5", fixtures::muICells(law, 200, 0.01, 75));
  const auto out = dir.path() / "out";
  const std::string args = "muI " + (dir.path() / "a.h5").string() + " " + (dir.path() / "b.h5").string() +
                           " --min-strain-rate-fraction 0 -o " + out.string();
  const CommandRun refused = wetgranFit(args, dir.path() / "log");
  EXPECT_EQ(refused.status, 1) << refused.output;  // issue 17 item 7: no rule the model refuses
  EXPECT_FALSE(std::filesystem::exists(out / "flowRule"));
  // --clamp-cohesion writes it with c = 0, and the warnings say why.
  const CommandRun r = wetgranFit(args + " --clamp-cohesion", dir.path() / "log");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("500 of 500 cells selected"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("warning: muI: fitted cohesion c"), std::string::npos) << r.output;
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("## Warnings"), std::string::npos);
  EXPECT_NE(report.find("--fix-cohesion 0"), std::string::npos);
}

TEST(WetgranFit, WarningsOfTheAveragingAreRepeated) {
  // Issue 10, item 4: fields whose band the grid did not resolve (gammadot low, eta high in
  // it) or whose phi exceeds 0.74 say so in /metadata; the fit repeats it, naming the file.
  TempFolder dir;
  fixtures::MuILaw law;
  law.mu2 = law.muS;
  CellTable warned = fixtures::muICells(law, 100, 0.01, 77);
  warned.runs.at(0).averagingWarnings = {"the averaging does not resolve the shear band at z = 1 mm",
                                         "phi exceeds 0.74"};
  const auto file = dir.path() / "f.h5";
  fixtures::writeCellTableHdf5(file, warned);
  const CommandRun r = wetgranFit("friction " + file.string() + " -o " + (dir.path() / "fr").string(), dir.path() / "log");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("wetgran-fit: warning: " + file.string() + ": the averaging does not resolve the shear band"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wetgran-fit: warning: " + file.string() + ": phi exceeds 0.74"), std::string::npos) << r.output;
  const std::string report = slurp(dir.path() / "fr" / "report.md");
  EXPECT_NE(report.find("- " + file.string() + ": the averaging does not resolve"), std::string::npos) << report;
  // Without the attribute (files before it, and clean fields): no such warning.
  fixtures::writeCellTableHdf5(file, fixtures::muICells(law, 100, 0.01, 77));
  const CommandRun clean = wetgranFit("friction " + file.string() + " -o " + (dir.path() / "fr").string(), dir.path() / "log");
  ASSERT_EQ(clean.status, 0) << clean.output;
  EXPECT_EQ(clean.output.find("does not resolve"), std::string::npos) << clean.output;
}

TEST(WetgranFit, FrictionAndTable) {
  TempFolder dir;
  fixtures::MuILaw law;
  law.mu2 = law.muS;  // constant friction 0.38, c = 5 Pa
  fixtures::writeCellTableHdf5(dir.path() / "f.h5", fixtures::muICells(law, 400, 0.01, 72));
  CommandRun r = wetgranFit("friction " + (dir.path() / "f.h5").string() + " -o " + (dir.path() / "fr").string(), dir.path() / "log");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto root = fixtures::parseFoamDictionary(slurp(dir.path() / "fr" / "flowRule"));
  const auto& m = *root->dicts.at("muICoeffs");
  EXPECT_EQ(m.entries.at("muS"), m.entries.at("mu2"));
  EXPECT_NEAR(std::stod(m.entries.at("muS")[0]), 0.38, 0.02 * 0.38);
  r = wetgranFit("table " + (dir.path() / "f.h5").string() + " --I-bins 6 --p-bins 2 -o " + (dir.path() / "tb").string(),
                 dir.path() / "log");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto table = fixtures::parseFoamDictionary(slurp(dir.path() / "tb" / "muTable"));
  // The table carries the strain rate of its I (DEM cells: Eq. 16 has the 1/2), in the
  // dictionary granularTable reads and in the JSON copy.
  EXPECT_EQ(table->entries.at("strainRateFactor"), std::vector<std::string>{"0.5"});
  EXPECT_EQ(nlohmann::json::parse(slurp(dir.path() / "tb" / "muTable.json"))["muTable"]["strainRateFactor"], 0.5);
  // Without /metadata the friction line is fitted but no flowRule can be written: said so.
  fixtures::writeCellTableHdf5(dir.path() / "nometa.h5", fixtures::muICells(law, 100, 0.01, 76), {"", "", false});
  r = wetgranFit("friction " + (dir.path() / "nometa.h5").string() + " -o " + (dir.path() / "fr2").string(), dir.path() / "log");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("flowRule not written"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "fr2" / "flowRule"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "fr2" / "flowRule.json"));
  EXPECT_EQ(fixtures::foamList(table->entries.at("I")).size(), 6u);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "tb" / "muTable.json"));
}

TEST(WetgranFit, PowerLawPerPressureLevelFromShippedExample) {
  TempFolder dir;
  const std::string csv = sourceDir() + "/cases/rheometer/F35_sodium_silicate_2pct.csv";
  const CommandRun r = wetgranFit("powerlaw " + csv + " -o " + dir.path().string(), dir.path() / "log");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"flowRule_pe4000Pa", "flowRule_pe8000Pa", "eta_gammadot.svg", "eta_I.svg", "report.md"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  }
  const auto root = fixtures::parseFoamDictionary(slurp(dir.path() / "flowRule_pe8000Pa"));
  const auto& g = *root->dicts.at("granularPowerLawCoeffs");
  EXPECT_NEAR(std::stod(g.entries.at("K").back()), 2603.0, 0.03 * 2603.0);
  EXPECT_NEAR(std::stod(g.entries.at("alpha")[0]), 1.10, 0.03 * 1.10);
  EXPECT_EQ(g.entries.count("strainRateFactor"), 0u);  // rheometer data: OpenFOAM's own strain rate
  EXPECT_EQ(g.entries.count("variable"), 0u);
}

TEST(WetgranFit, AlphaAboveOneIsWarnedInOutputReportAndDictionary) {
  // Table 1, resin: alpha = 0.90 at 4 kPa (stress rises with the rate), 1.07 at 8 kPa
  // (falls: ill-posed). The warning reaches stderr, report.md and the 8 kPa flowRule only.
  TempFolder dir;
  const std::string csv = sourceDir() + "/cases/rheometer/F35_resin_1pct.csv";
  const CommandRun r = wetgranFit("powerlaw " + csv + " -o " + dir.path().string(), dir.path() / "log");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: powerLaw (p_e = 8 kPa): alpha = 1.07"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning: powerLaw (p_e = 4 kPa): alpha"), std::string::npos) << r.output;
  const std::string report = slurp(dir.path() / "report.md");
  EXPECT_NE(report.find("## Warnings"), std::string::npos) << report;
  EXPECT_NE(report.find("alpha = 1.07"), std::string::npos) << report;
  EXPECT_NE(report.find("ill-posed"), std::string::npos) << report;
  const std::string high = slurp(dir.path() / "flowRule_pe8000Pa");
  EXPECT_NE(high.find("// WARNING: powerLaw (p_e = 8 kPa): alpha = 1.07"), std::string::npos) << high;
  EXPECT_EQ(slurp(dir.path() / "flowRule_pe4000Pa").find("WARNING"), std::string::npos);
  // the comment leaves the dictionary as it was
  const auto root = fixtures::parseFoamDictionary(high);
  EXPECT_NEAR(std::stod(root->dicts.at("granularPowerLawCoeffs")->entries.at("alpha")[0]), 1.07, 0.03 * 1.07);
}

TEST(WetgranFit, PiecewiseOnRheometerData) {
  TempFolder dir;
  const std::string csv = sourceDir() + "/cases/rheometer/F35_resin_1pct.csv";
  const CommandRun r = wetgranFit("piecewise " + csv + " --breaks 1 -o " + dir.path().string(), dir.path() / "log");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(slurp(dir.path() / "flowRule.json"));
  EXPECT_EQ(j["fits"].size(), 2u);
  EXPECT_EQ(j["fits"][0]["law"], "piecewisePowerLaw");
}

TEST(WetgranFit, ErrorsNameTheFile) {
  TempFolder dir;
  const auto junk = dir.write("junk.dat", "this is not a table\n1 2 3\n");
  CommandRun r = wetgranFit("muI " + junk.string() + " -o " + (dir.path() / "o").string(), dir.path() / "log");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("junk.dat"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown column"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "o" / "flowRule"));

  const std::string csv = sourceDir() + "/cases/rheometer/F35_resin_1pct.csv";
  r = wetgranFit("muI " + csv, dir.path() / "log");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("use 'powerlaw'"), std::string::npos) << r.output;

  r = wetgranFit("powerlaw " + (dir.path() / "missing.csv").string(), dir.path() / "log");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("missing.csv' does not exist"), std::string::npos) << r.output;

  // Cells without /metadata and no --particle-diameter: muI says what is missing.
  fixtures::writeCellTableHdf5(dir.path() / "nometa.h5", fixtures::muICells({}, 100, 0.01, 73), {"", "", false});
  r = wetgranFit("muI " + (dir.path() / "nometa.h5").string() + " -o " + (dir.path() / "o2").string(), dir.path() / "log");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--particle-diameter"), std::string::npos) << r.output;
}
