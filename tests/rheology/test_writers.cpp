// Writers: the flowRule dictionary (exact keys and dimension sets of
// docs/file-formats.md), muTable, the JSON copy, and atomic file output.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "foamDictionaryParser.hpp"
#include "common/atomicWrite.hpp"
#include "rheology/writers/flowRuleJson.hpp"
#include "rheology/fits/muOfI.hpp"
#include "rheology/fits/muTable.hpp"
#include "rheology/writers/openFoamDictionary.hpp"
#include "rheology/fits/powerLaw.hpp"
#include "syntheticData.hpp"
#include "tempFolder.hpp"

using namespace wetgran::rheology;

using fixtures::grid;
using fixtures::FoamDict;

namespace {
std::set<std::string> keysOf(const FoamDict& d) { return {d.order.begin(), d.order.end()}; }

// `name [d d d d d d d] value` -> dims and value; fails the test if the form is wrong.
void expectDimensioned(const FoamDict& d, const std::string& key, const std::string& dims, double value) {
  ASSERT_TRUE(d.entries.count(key)) << key;
  const auto& t = d.entries.at(key);
  ASSERT_EQ(t.size(), 11u) << key << ": expected 'name [7 exponents] value'";
  EXPECT_EQ(t[0], key);
  std::string got;
  for (int k = 1; k <= 9; ++k) got += (k > 1 ? " " : "") + t[k];
  EXPECT_EQ(got, "[ " + dims + " ]") << key;
  EXPECT_NEAR(std::stod(t[10]), value, 1e-5 * std::abs(value)) << key;
}

MuICoeffs muICoeffs(double muS, double mu2, double I0, double c, double dP, double rhoP) {
  MuICoeffs m;
  m.muS = muS;
  m.mu2 = mu2;
  m.I0 = I0;
  m.c = c;
  m.dP = dP;
  m.rhoP = rhoP;
  return m;
}

GranularPowerLawCoeffs powerLawCoeffs(double K, double alpha) {
  GranularPowerLawCoeffs g;
  g.K = K;
  g.alpha = alpha;
  return g;
}

void expectPlain(const FoamDict& d, const std::string& key, double value) {
  ASSERT_TRUE(d.entries.count(key)) << key;
  ASSERT_EQ(d.entries.at(key).size(), 1u) << key << " must be a plain number";
  EXPECT_NEAR(std::stod(d.entries.at(key)[0]), value, 1e-5 * std::abs(value)) << key;
}
}  // namespace

TEST(FlowRuleDictionary, ExactKeysAndDimensionSets) {
  const MuICoeffs mu = muICoeffs(0.38, 0.64, 0.28, 5.0, 1.8e-4, 2650.0);
  const GranularPowerLawCoeffs pl = powerLawCoeffs(2084.0, 0.90);
  const auto root = fixtures::parseFoamDictionary(flowRuleDictionary(mu, pl, "test\nsecond line"));
  EXPECT_EQ(keysOf(*root), (std::set<std::string>{"FoamFile", "muICoeffs", "granularPowerLawCoeffs"}));
  const FoamDict& header = *root->dicts.at("FoamFile");
  EXPECT_EQ(header.entries.at("class").at(0), "dictionary");
  EXPECT_EQ(header.entries.at("object").at(0), "flowRule");
  EXPECT_EQ(header.entries.at("format").at(0), "ascii");

  const FoamDict& m = *root->dicts.at("muICoeffs");
  EXPECT_EQ(keysOf(m), (std::set<std::string>{"muS", "mu2", "I0", "c", "dP", "rhoP"}));
  expectPlain(m, "muS", 0.38);
  expectPlain(m, "mu2", 0.64);
  expectPlain(m, "I0", 0.28);
  expectDimensioned(m, "c", "1 -1 -2 0 0 0 0", 5.0);
  expectDimensioned(m, "dP", "0 1 0 0 0 0 0", 1.8e-4);
  expectDimensioned(m, "rhoP", "1 -3 0 0 0 0 0", 2650.0);

  const FoamDict& g = *root->dicts.at("granularPowerLawCoeffs");
  EXPECT_EQ(keysOf(g), (std::set<std::string>{"K", "alpha", "gammaDotRef"}));
  expectDimensioned(g, "K", "1 -1 -1 0 0 0 0", 2084.0);
  expectPlain(g, "alpha", 0.90);
  expectDimensioned(g, "gammaDotRef", "0 0 -1 0 0 0 0", 1.0);
}

TEST(FlowRuleDictionary, OnlyTheFittedBlock) {
  const auto root = fixtures::parseFoamDictionary(
      flowRuleDictionary(std::nullopt, powerLawCoeffs(1807.0, 1.11), ""));
  EXPECT_EQ(keysOf(*root), (std::set<std::string>{"FoamFile", "granularPowerLawCoeffs"}));
}

TEST(FlowRuleDictionary, DemRulesCarryTheStrainRateFactorAndTheIForm) {
  // Fitted to DEM cells: strainRateFactor 0.5 (Eq. 16 has the 1/2), and the power law
  // in I with IRef, dP, rhoP (the keys foam_solver's granularPowerLaw reads with `variable I`).
  MuICoeffs m = muICoeffs(0.38, 0.64, 0.28, 5.0, 2e-3, 2000.0);
  m.strainRateFactor = 0.5;
  GranularPowerLawCoeffs g = powerLawCoeffs(0.3, 1.0);
  g.inI = true;
  g.dP = 2e-3;
  g.rhoP = 2000.0;
  g.strainRateFactor = 0.5;
  const auto root = fixtures::parseFoamDictionary(flowRuleDictionary(m, g, ""));
  const FoamDict& mu = *root->dicts.at("muICoeffs");
  EXPECT_EQ(keysOf(mu), (std::set<std::string>{"muS", "mu2", "I0", "c", "dP", "rhoP", "strainRateFactor"}));
  expectPlain(mu, "strainRateFactor", 0.5);
  const FoamDict& pl = *root->dicts.at("granularPowerLawCoeffs");
  EXPECT_EQ(keysOf(pl), (std::set<std::string>{"variable", "K", "alpha", "IRef", "dP", "rhoP", "strainRateFactor"}));
  EXPECT_EQ(pl.entries.at("variable"), std::vector<std::string>{"I"});
  expectDimensioned(pl, "K", "1 -1 -1 0 0 0 0", 0.3);
  expectPlain(pl, "IRef", 1.0);
  expectDimensioned(pl, "dP", "0 1 0 0 0 0 0", 2e-3);
  expectDimensioned(pl, "rhoP", "1 -3 0 0 0 0 0", 2000.0);
}

TEST(FlowRuleDictionary, StandardErrorsAreCommentsOnly) {
  const CellTable t = fixtures::muICells({}, 300, 0.01, 51);
  const FitResult f = fitMuI(t.I, t.p, t.tau);
  MuICoeffs m = muICoeffs(f.value("muS"), f.value("mu2"), f.value("I0"), f.value("c"), 2e-3, 2000.0);
  m.fit = &f;
  const std::string text = flowRuleDictionary(m, std::nullopt, "");
  EXPECT_NE(text.find("+-"), std::string::npos);
  const auto root = fixtures::parseFoamDictionary(text);
  expectPlain(*root->dicts.at("muICoeffs"), "muS", f.value("muS"));
}

TEST(MuTableDictionary, ListsHaveTheRightShape) {
  const CellTable t = fixtures::muICells({}, 3000, 0.01, 52, 1e-3, 0.5, 50.0, 800.0);
  const FlowPoints pts = allCells(t);
  const MuTable table = binMuTable(pts, grid(8, 4));
  const auto root = fixtures::parseFoamDictionary(muTableDictionary(table, std::nullopt, "x"));
  EXPECT_EQ(keysOf(*root), (std::set<std::string>{"FoamFile", "I", "p", "mu"}));
  const auto I = fixtures::foamList(root->entries.at("I"));
  const auto p = fixtures::foamList(root->entries.at("p"));
  ASSERT_EQ(I.size(), 8u);
  ASSERT_EQ(p.size(), 4u);
  for (std::size_t k = 1; k < I.size(); ++k) EXPECT_GT(I[k], I[k - 1]);
  for (std::size_t k = 1; k < p.size(); ++k) EXPECT_GT(p[k], p[k - 1]);
  // mu ( (row) (row) ... ): one row per p, each with one value per I.
  const auto& mu = root->entries.at("mu");
  std::size_t rows = 0, inRow = 0;
  for (std::size_t k = 1; k + 1 < mu.size(); ++k) {
    if (mu[k] == "(") inRow = 0;
    else if (mu[k] == ")") { EXPECT_EQ(inRow, 8u); ++rows; }
    else ++inRow;
  }
  EXPECT_EQ(rows, 4u);
}

TEST(MuTableDictionary, CarriesTheStrainRateFactorOfItsI) {
  // A DEM table's I uses the paper's Eq. 16 strain rate (with the 1/2): the table says
  // so itself, and granularTable takes it from there (docs/foam-solver.md).
  const CellTable t = fixtures::muICells({}, 600, 0.01, 53, 1e-3, 0.5, 50.0, 800.0);
  const MuTable table = binMuTable(allCells(t), grid(4, 2));
  const auto root = fixtures::parseFoamDictionary(muTableDictionary(table, 0.5, "x"));
  EXPECT_EQ(keysOf(*root), (std::set<std::string>{"FoamFile", "strainRateFactor", "I", "p", "mu"}));
  expectPlain(*root, "strainRateFactor", 0.5);
}

TEST(FlowRuleJson, CarriesUncertaintiesAndRange) {
  std::vector<double> g, eta;
  for (double x = 0.4; x < 200; x *= 1.3) {
    g.push_back(x);
    eta.push_back(powerLaw(x, 2084, 0.9) * (1.0 + 0.01 * std::sin(7 * x)));
  }
  const FitResult f = fitPowerLaw(g, eta);
  const nlohmann::json j = nlohmann::json::parse(fitToJson(f, true).dump());
  EXPECT_EQ(j["law"], "powerLaw");
  EXPECT_NEAR(j["parameters"]["K"]["value"].get<double>(), f.value("K"), 1e-9);
  EXPECT_GT(j["parameters"]["alpha"]["standardError"].get<double>(), 0.0);
  EXPECT_TRUE(j["parameters"]["gammaDotRef"]["fixed"].get<bool>());
  EXPECT_EQ(j["covariance"].size(), 3u);
  EXPECT_EQ(j["covarianceOrder"][0], "K");
  EXPECT_NEAR(j["covariance"][1][1].get<double>(), std::pow(f.parameter("alpha").standardError, 2), 1e-15);
  EXPECT_NEAR(j["dataRange"]["gammadot"]["min"].get<double>(), 0.4, 1e-12);
  EXPECT_EQ(j["residuals"].size(), g.size());
  EXPECT_GT(j["rSquared"].get<double>(), 0.99);
}

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporary) {
  fixtures::TempFolder dir;
  const auto file = dir.path() / "sub" / "flowRule";
  wetgran::common::writeTextAtomically(file, "first", wetgran::common::MissingFolder::create);
  wetgran::common::writeTextAtomically(file, "second", wetgran::common::MissingFolder::create);
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "second");
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(file.parent_path())) {
    ++files;
    EXPECT_EQ(e.path().filename(), "flowRule");
  }
  EXPECT_EQ(files, 1u);
  // A folder that cannot be created is reported with its name.
  dir.write("blocker", "x");
  try {
    wetgran::common::writeTextAtomically(dir.path() / "blocker" / "flowRule", "y", wetgran::common::MissingFolder::create);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("blocker"), std::string::npos) << e.what();
  }
}
