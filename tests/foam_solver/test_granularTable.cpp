// granularTable: mu(I, p) from the DEM table, bilinear in (ln I, p), clamped outside.
#include "foamTestMesh.hpp"

#include "viscosityModel.H"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace wetgranTest;

namespace {

FoamTestMesh* gMesh = nullptr;

// A table bilinear in (ln I, p): interpolation must reproduce it exactly inside.
double tableMu(double I, double p) {
  const double l = std::log(I);
  return 0.5 + 0.02*l + 2e-5*p + 1e-6*l*p;
}
const double kI[] = {1e-3, 1e-2, 1e-1};
const double kP[] = {1000, 3000, 5000};

void writeTable(const std::string& path, const std::string& I, const std::string& p, const std::string& mu,
                const std::string& extra = "") {
  std::ofstream out(path);
  out << "FoamFile { version 2.0; format ascii; class dictionary; location \"constant\"; object muTable; }\n"
      << extra << "\nI\n(\n" << I << "\n);\np\n(\n" << p << "\n);\nmu\n(\n" << mu << "\n);\n";
}

// The good table with `extra` entries (a DEM table's strainRateFactor 0.5).
void writeGoodTable(const std::string& path, const std::string& extra = "") {
  std::ostringstream mu;
  mu.precision(17);
  for (double p : kP) {
    mu << "    (";
    for (double I : kI) mu << " " << tableMu(I, p);
    mu << " )\n";
  }
  writeTable(path, "1e-3 1e-2 1e-1", "1000 3000 5000", mu.str(), extra);
}

class GranularTable : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();
    gMesh = new FoamTestMesh();
    if (gMesh->error().empty()) writeGoodTable(gMesh->caseDir() + "/constant/muTable");
  }
  static void TearDownTestSuite() {
    delete gMesh;
    gMesh = nullptr;
  }
  void SetUp() override {
    if (!gMesh->error().empty()) GTEST_SKIP() << "no OpenFOAM test mesh: " << gMesh->error();
  }

  static std::string dictText(const std::string& file, const std::string& extra) {
    return "transportModel granularTable; granularTableCoeffs { file \"" + file + "\";"
           " dP dP [0 1 0 0 0 0 0] 1.8e-4; rhoP rhoP [1 -3 0 0 0 0 0] 1400; c c [1 -1 -2 0 0 0 0] 20;"
           " rho rho [1 -3 0 0 0 0 0] 1400; gammaDotMin gammaDotMin [0 0 -1 0 0 0 0] 1e-3;"
           " nuMax nuMax [0 2 -1 0 0 0 0] 1e3; " + extra + " }";
  }

  // `extra`: more keys of granularTableCoeffs (strainRateFactor).
  Foam::autoPtr<Foam::viscosityModel> model(double G, const std::string& file = "muTable",
                                            const std::string& extra = "") {
    const Foam::dictionary d = FoamTestMesh::dict(dictText(file, extra));
    const Foam::volVectorField& U = gMesh->shearVelocity(G);  // before flux(), which needs U
    return Foam::viscosityModel::New("nu", d, U, gMesh->flux());
  }

  std::string errorOf(const std::string& file, const std::string& extra = "") {
    try {
      model(100, file, extra);
    } catch (const Foam::error& e) {
      return std::string(e.message()) + " " + e.what();
    }
    return "";
  }
};

double inertialNumber(double G, double p) { return G*1.8e-4/std::sqrt(p/1400); }

TEST_F(GranularTable, InterpolatesBilinearlyInLnIAndP) {
  const double G = 100;
  const auto& p = gMesh->pressure(Foam::dimPressure, 2000, 2000);  // 2000..4000 Pa
  auto m = model(G);
  const Foam::tmp<Foam::volScalarField> tnu = m->nu();
  forAll(p, i) {
    const double I = inertialNumber(G, p[i]);
    ASSERT_GT(I, kI[0]);
    ASSERT_LT(I, kI[2]);
    const double want = (tableMu(I, p[i])*p[i] + 20)/(1400*G);
    EXPECT_NEAR(tnu()[i], want, 1e-12*want) << "cell " << i << " I = " << I << " p = " << p[i];
  }
}

TEST_F(GranularTable, ClampsOutsideTheTableAndStaysFinite) {
  {
    // p above the table: mu of the p = 5000 row at the cell's I
    const double G = 300;
    const auto& p = gMesh->pressure(Foam::dimPressure, 8000, 0);
    auto m = model(G);
    const double I = inertialNumber(G, 8000);
    const double want = (tableMu(I, 5000)*8000 + 20)/(1400*G);
    EXPECT_NEAR(m->nu()()[0], want, 1e-12*want);
    (void)p;
  }
  {
    // p <= 0 (1/I = 0, I = inf): mu of the largest I, times p_G = 0: nu = c/(rho G)
    const double G = 10;
    const auto& p = gMesh->pressure(Foam::dimPressure, -500, 0);
    auto m = model(G);
    const Foam::tmp<Foam::volScalarField> tnu = m->nu();
    forAll(p, i) {
      ASSERT_TRUE(std::isfinite(tnu()[i]));
      EXPECT_NEAR(tnu()[i], 20/(1400*G), 1e-12);
    }
  }
  {
    // gammaDot = 0: the floor 1e-3/s keeps nu finite; I = 5.4e-8 is below the table: mu(I = 1e-3)
    const auto& p = gMesh->pressure(Foam::dimPressure, 3000, 0);
    auto m = model(0);
    ASSERT_LT(inertialNumber(1e-3, 3000), kI[0]);
    const double want = (tableMu(kI[0], 3000)*3000 + 20)/(1400*1e-3);
    EXPECT_NEAR(m->nu()()[0], want, 1e-12*want);
    (void)p;
  }
}

TEST_F(GranularTable, BadTablesNameTheEntryAndTheFile) {
  gMesh->pressure(Foam::dimPressure, 3000, 0);
  const std::string dir = gMesh->caseDir() + "/constant/";
  writeTable(dir + "decreasingI", "1e-2 1e-3", "1000", "(0.5 0.5)");
  writeTable(dir + "zeroI", "0 1e-3", "1000", "(0.5 0.5)");
  writeTable(dir + "rows", "1e-3 1e-2", "1000 2000", "(0.5 0.5)");
  writeTable(dir + "columns", "1e-3 1e-2", "1000", "(0.5 0.5 0.5)");
  writeTable(dir + "negativeMu", "1e-3 1e-2", "1000", "(0.5 -0.5)");
  const std::pair<std::string, std::string> cases[] = {
      {"decreasingI", "I"}, {"zeroI", "I"}, {"rows", "mu"}, {"columns", "mu"}, {"negativeMu", "mu"}};
  for (const auto& c : cases) {
    const std::string what = errorOf(c.first);
    ASSERT_FALSE(what.empty()) << "no error for table " << c.first;
    EXPECT_NE(what.find("entry " + c.second), std::string::npos) << what;
    EXPECT_NE(what.find(c.first), std::string::npos) << "the file is not named: " << what;
  }
  const std::string missing = errorOf("noSuchTable");
  EXPECT_NE(missing.find("noSuchTable"), std::string::npos) << missing;
}

// How often `what` occurs in `text`.
std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

TEST_F(GranularTable, ADemTableCarriesItsStrainRateFactor) {
  // A DEM table (wetgran-fit table) says strainRateFactor 0.5 (Eq. 16 has the 1/2). With
  // the Couette case's default (no key in granularTableCoeffs) I is the one of the
  // explicit factor: I = 0.5 G dP / sqrt(p/rhoP), not twice that.
  const double G = 100;
  const auto& p = gMesh->pressure(Foam::dimPressure, 2000, 2000);
  const std::string dir = gMesh->caseDir() + "/constant/";
  writeGoodTable(dir + "demTable", "strainRateFactor 0.5;");
  auto byTable = model(G, "demTable");
  auto explicitFactor = model(G, "muTable", "strainRateFactor 0.5;");  // the table without the key
  auto bothAgree = model(G, "demTable", "strainRateFactor 0.5;");
  const Foam::tmp<Foam::volScalarField> nuTable = byTable->nu(), nuExplicit = explicitFactor->nu(),
                                        nuBoth = bothAgree->nu();
  forAll(p, i) {
    const double I = 0.5*inertialNumber(G, p[i]);
    ASSERT_GT(I, kI[0]);
    const double want = (tableMu(I, p[i])*p[i] + 20)/(1400*G);
    EXPECT_NEAR(nuTable()[i], want, 1e-12*want) << "cell " << i;
    EXPECT_EQ(nuTable()[i], nuExplicit()[i]) << "cell " << i;
    EXPECT_EQ(nuTable()[i], nuBoth()[i]) << "cell " << i;
  }
  // A different factor in the coefficients would put I off by their ratio: an error that
  // names the key, both values and the table.
  const std::string conflict = errorOf("demTable", "strainRateFactor 1;");
  EXPECT_NE(conflict.find("strainRateFactor 1 in"), std::string::npos) << conflict;
  EXPECT_NE(conflict.find("contradicts strainRateFactor 0.5"), std::string::npos) << conflict;
  EXPECT_NE(conflict.find("demTable"), std::string::npos) << conflict;
  // The table's own factor is checked like its other entries.
  writeGoodTable(dir + "zeroFactor", "strainRateFactor 0;");
  const std::string bad = errorOf("zeroFactor");
  EXPECT_NE(bad.find("entry strainRateFactor"), std::string::npos) << bad;
  EXPECT_NE(bad.find("zeroFactor"), std::string::npos) << bad;
}

TEST_F(GranularTable, WarnsOnceWhereMuFallsWithI) {
  // At a given p, tau = mu p falls with the rate where mu falls with I (local alpha > 1,
  // as a power law's, Eq. 2): ill-posed; said once per run, not per time step or re-read.
  gMesh->pressure(Foam::dimPressure, 3000, 0);
  const std::string dir = gMesh->caseDir() + "/constant/";
  writeTable(dir + "fallingTable", "1e-3 1e-2 1e-1", "1000 3000", "(0.5 0.6 0.7) (0.5 0.6 0.3)",
             "strainRateFactor 1;");
  for (const std::string file : {"fallingTable", "muTable"}) {
    ::testing::internal::CaptureStdout();
    {
      auto m = model(100, file);
      for (int step = 0; step < 3; ++step) m->correct();
      EXPECT_TRUE(m->read(FoamTestMesh::dict(dictText(file, ""))));
      m->correct();
    }
    const std::string log = ::testing::internal::GetCapturedStdout();
    EXPECT_EQ(occurrences(log, "ill-posed"), file == "fallingTable" ? 1u : 0u) << file << ": " << log;
    if (file == "fallingTable") {
      EXPECT_NE(log.find("mu falls with I in 1 of 4 steps"), std::string::npos) << log;
      EXPECT_NE(log.find("p = 3000 Pa"), std::string::npos) << log;
    } else {
      // the good table says nothing of its strain rate, and neither does the dictionary: said once
      EXPECT_EQ(occurrences(log, "does not say which strain rate"), 1u) << log;
    }
  }
}

}  // namespace
