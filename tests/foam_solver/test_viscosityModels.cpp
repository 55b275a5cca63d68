// Unit tests of the granular viscosity models on a small OpenFOAM mesh: the
// viscosity equals the closed form for prescribed U and p, the floors and limits
// hold, p <= 0 and gammaDot = 0 give finite values, bad coefficients stop with a
// FatalIOError that names the key.
#include "foamTestMesh.hpp"

#include "viscosityModel.H"
#include "muI.H"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

using namespace wetgranTest;

namespace {

FoamTestMesh* gMesh = nullptr;

class ViscosityModels : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();
    gMesh = new FoamTestMesh();
  }
  static void TearDownTestSuite() {
    delete gMesh;
    gMesh = nullptr;
  }
  void SetUp() override {
    if (!gMesh->error().empty()) GTEST_SKIP() << "no OpenFOAM test mesh: " << gMesh->error();
  }

  Foam::autoPtr<Foam::viscosityModel> model(const std::string& text) {
    const Foam::dictionary d = FoamTestMesh::dict(text);
    const Foam::volVectorField& U = gMesh->shearVelocity(G_);  // before flux(), which needs U
    return Foam::viscosityModel::New("nu", d, U, gMesh->flux());
  }

  // Compares nu in every cell and boundary face with expected(p at that point).
  void expectEverywhere(const Foam::viscosityModel& m, const std::function<double(double)>& expected,
                        const Foam::volScalarField& p, double relTol = 1e-12) {
    const Foam::tmp<Foam::volScalarField> tnu = m.nu();
    const Foam::volScalarField& nu = tnu();
    forAll(nu, i) {
      const double want = expected(p[i]);
      ASSERT_TRUE(std::isfinite(nu[i])) << "cell " << i;
      EXPECT_NEAR(nu[i], want, relTol*std::abs(want) + 1e-300) << "cell " << i << ", p = " << p[i];
    }
    forAll(nu.boundaryField(), patchi) {
      const Foam::scalarField& nuf = nu.boundaryField()[patchi];
      const Foam::scalarField nup(m.nu(patchi));
      const Foam::scalarField& pf = p.boundaryField()[patchi];
      forAll(nuf, facei) {
        const double want = expected(pf[facei]);
        ASSERT_TRUE(std::isfinite(nuf[facei]));
        EXPECT_NEAR(nuf[facei], want, relTol*std::abs(want) + 1e-300) << "face " << facei;
        EXPECT_EQ(nup[facei], nuf[facei]);
      }
    }
  }

  // What the error says, or "" where no Foam error was thrown.
  std::string errorOf(const std::string& text) {
    try {
      model(text);
    } catch (const Foam::error& e) {
      return std::string(e.message()) + " " + std::string(e.what());
    }
    return "";
  }

  double G_ = 5.0;
};

// The muI dictionary with the given extra keys inside muICoeffs.
std::string muIDict(const std::string& extra) {
  return "transportModel muI; muICoeffs { muS 0.38; mu2 0.64; I0 0.28;"
         " c c [1 -1 -2 0 0 0 0] 50; dP dP [0 1 0 0 0 0 0] 1.8e-4; rhoP rhoP [1 -3 0 0 0 0 0] 2650;"
         " gammaDotMin gammaDotMin [0 0 -1 0 0 0 0] 1e-3; nuMax nuMax [0 2 -1 0 0 0 0] 1e3; " +
         extra + " }";
}

// Jop et al. (2006) with cohesion, written here independently of the model.
double muIClosedForm(double gammaDot, double pAbs, double rho, double pMin = 0, double gammaDotMin = 1e-3,
                     double nuMax = 1e3, double nuMin = 0, double c = 50, double f = 1) {
  const double muS = 0.38, mu2 = 0.64, I0 = 0.28, dP = 1.8e-4, rhoP = 2650;
  const double gd = std::max(gammaDot, gammaDotMin);
  const double p = std::max(pAbs, pMin);
  const double mu = p > 0 ? muS + (mu2 - muS)/(I0/(f*gd*dP/std::sqrt(p/rhoP)) + 1) : mu2;
  return std::min(nuMax, std::max(nuMin, (mu*p + c)/(rho*gd)));
}

TEST_F(ViscosityModels, MuIEqualsClosedFormForKinematicPressure) {
  // simpleFoam: p kinematic [m2/s2], p_abs = rho p + pRef
  const double rho = 1400, pRef = 4000;
  auto& p = gMesh->pressure(Foam::dimPressure/Foam::dimDensity, 0.5, 2.0);
  auto m = model(muIDict("rho rho [1 -3 0 0 0 0 0] 1400; pRef pRef [1 -1 -2 0 0 0 0] 4000;"));
  expectEverywhere(*m, [&](double pk) { return muIClosedForm(G_, rho*pk + pRef, rho); }, p);
}

TEST_F(ViscosityModels, MuIEqualsClosedFormForPressureInPascal) {
  // interFoam: p in Pa; rho from the phase dictionary, not from muICoeffs
  auto& p = gMesh->pressure(Foam::dimPressure, 300, 5000);
  auto m = model("rho rho [1 -3 0 0 0 0 0] 1500; " + muIDict(""));
  expectEverywhere(*m, [&](double pa) { return muIClosedForm(G_, pa, 1500); }, p);
}

TEST_F(ViscosityModels, MuIHydrostaticPartAndStrainRateFactor) {
  // p_abs = rho p + pRef + rho g.(x - ref), g = (0 0 -10), ref at z = 1: + rho 10 (1 - z)
  auto& p = gMesh->pressure(Foam::dimPressure/Foam::dimDensity, 0, 0);
  auto m = model(muIDict("rho rho [1 -3 0 0 0 0 0] 1000; pRef pRef [1 -1 -2 0 0 0 0] 100;"
                         " g g [0 1 -2 0 0 0 0] (0 0 -10); hydrostaticRef hydrostaticRef [0 1 0 0 0 0 0] (0 0 1);"
                         " strainRateFactor 0.5;"));
  const Foam::tmp<Foam::volScalarField> tnu = m->nu();
  const Foam::volVectorField& C = gMesh->mesh().C();
  forAll(C, i) {
    const double want = muIClosedForm(G_, 100 + 1000*10*(1 - C[i].z()), 1000, 0, 1e-3, 1e3, 0, 50, 0.5);
    EXPECT_NEAR(tnu()[i], want, 1e-12*want);
  }
  (void)p;
}

TEST_F(ViscosityModels, MuIWithoutSolverPressureUsesTheOverburdenOnly) {
  // pName none: the solver's p (here 1e5 Pa everywhere) is not read, pG = rho g (ref - z)
  auto& p = gMesh->pressure(Foam::dimPressure, 1e5, 1e5);
  auto m = model(muIDict("rho rho [1 -3 0 0 0 0 0] 1000; pName none;"
                         " g g [0 1 -2 0 0 0 0] (0 0 -10); hydrostaticRef hydrostaticRef [0 1 0 0 0 0 0] (0 0 0.5);"));
  const Foam::tmp<Foam::volScalarField> tnu = m->nu();
  const Foam::volVectorField& C = gMesh->mesh().C();
  int above = 0;
  forAll(C, i) {
    const double want = muIClosedForm(G_, 1000*10*(0.5 - C[i].z()), 1000);
    EXPECT_NEAR(tnu()[i], want, 1e-12*want) << "cell " << i;
    above += C[i].z() > 0.5;  // above the reference: pG floored at 0, mu = mu2
  }
  EXPECT_GT(above, 0);
  (void)p;
}

TEST_F(ViscosityModels, MuIFloorsAndLimitsHoldAndStayFinite) {
  // gammaDot = 0 and p <= 0: the floors decide, nu is finite and within [nuMin, nuMax]
  G_ = 0;
  auto& p = gMesh->pressure(Foam::dimPressure, -2000, 1000);  // -2000..-1000 Pa
  {
    auto m = model("rho 1400; " + muIDict("pMin pMin [1 -1 -2 0 0 0 0] 10; nuMax nuMax [0 2 -1 0 0 0 0] 1e9;"));
    const double want = muIClosedForm(0, 10, 1400, 10, 1e-3, 1e9);  // p = pMin, gammaDot = gammaDotMin
    expectEverywhere(*m, [&](double) { return want; }, p);
  }
  {
    // the cap: with c = 5000 Pa, (mu p + c)/(rho gammaDotMin) = 3.6e3 is above nuMax = 1e3
    auto m = model("rho 1400; " + muIDict("pMin pMin [1 -1 -2 0 0 0 0] 10; c c [1 -1 -2 0 0 0 0] 5000;"));
    expectEverywhere(*m, [&](double) { return 1e3; }, p);
  }
  {
    // no pressure floor and no cohesion: p_G = 0, mu = mu2 (1/I = 0), nu = nuMin exactly
    auto m = model("rho 1400; " + muIDict("c 0; nuMin nuMin [0 2 -1 0 0 0 0] 1e-6;"));
    expectEverywhere(*m, [&](double) { return 1e-6; }, p);
  }
}

TEST_F(ViscosityModels, MuIReadRereadsTheSameKeys) {
  auto& p = gMesh->pressure(Foam::dimPressure, 1000, 0);
  auto m = model("rho 1400; " + muIDict(""));
  const double before = m->nu()()[0];
  EXPECT_NEAR(before, muIClosedForm(G_, 1000, 1400), 1e-12*before);
  // read() with a new cohesion and density: the next correct() uses them
  const Foam::dictionary d = FoamTestMesh::dict("rho 1000; " + muIDict("c c [1 -1 -2 0 0 0 0] 500;"));
  ASSERT_TRUE(m->read(d));
  m->correct();
  EXPECT_NEAR(m->nu()()[0], muIClosedForm(G_, 1000, 1000, 0, 1e-3, 1e3, 0, 500), 1e-12);
  (void)p;
}

// Barker et al. (2015): ill-posed where 4 Q^2 - 4 Q + mu^2 (1 - Q/2) > 0, Q = I mu'/mu.
double illPosedness(double I) {
  const double muS = 0.38, mu2 = 0.64, I0 = 0.28;
  const double mu = muS + (mu2 - muS)*I/(I0 + I);
  const double Q = I*(mu2 - muS)*I0/((I0 + I)*(I0 + I))/mu;
  return 4*Q*Q - 4*Q + mu*mu*(1 - Q/2);
}

TEST_F(ViscosityModels, MuIPartialRegularisationIsContinuousAtTheWellPosednessBound) {
  gMesh->pressure(Foam::dimPressure, 1000, 0);
  auto m = model("rho 1400; " + muIDict("partialRegularisation true;"));
  const auto& law = dynamic_cast<const Foam::viscosityModels::muI&>(*m);
  const double IN = law.IN();
  ASSERT_GT(IN, 0);
  // I_N is where the criterion changes sign from ill- to well-posed
  EXPECT_GT(illPosedness(IN*(1 - 1e-6)), 0);
  EXPECT_LT(illPosedness(IN*(1 + 1e-6)), 0);
  // mu and mu' continuous at I_N: one-sided values and slopes agree
  const double h = 1e-7*IN;
  const double muBelow = law.muOfInverseI(1/(IN - h)), muAbove = law.muOfInverseI(1/(IN + h));
  EXPECT_NEAR(muBelow, muAbove, 1e-6);
  const double slopeBelow = (law.muOfInverseI(1/(IN - h)) - law.muOfInverseI(1/(IN - 2*h)))/h;
  const double slopeAbove = (law.muOfInverseI(1/(IN + 2*h)) - law.muOfInverseI(1/(IN + h)))/h;
  EXPECT_NEAR(slopeBelow, slopeAbove, 1e-3*std::abs(slopeAbove));
  // below I_N the regularised mu falls toward 0 as I -> 0, and is finite
  EXPECT_LT(law.muOfInverseI(1/(1e-3*IN)), law.muOfInverseI(1/(0.5*IN)));
  EXPECT_GT(law.muOfInverseI(1e300), 0);
  EXPECT_TRUE(std::isfinite(law.muOfInverseI(1e300)));
  // above I_N the law is Jop's
  const double I = 10*IN;
  EXPECT_NEAR(law.muOfInverseI(1/I), 0.38 + 0.26*I/(0.28 + I), 1e-14);
}

TEST_F(ViscosityModels, GranularPowerLawEqualsClosedForm) {
  auto& p = gMesh->pressure(Foam::dimPressure, 4000, 0);
  const std::string coeffs =
      "K K [1 -1 -1 0 0 0 0] 2084; alpha 0.9; gammaDotRef gammaDotRef [0 0 -1 0 0 0 0] 2;"
      " rho rho [1 -3 0 0 0 0 0] 1400; gammaDotMin gammaDotMin [0 0 -1 0 0 0 0] 1e-3;"
      " nuMax nuMax [0 2 -1 0 0 0 0] 1e3;";
  {
    auto m = model("transportModel granularPowerLaw; granularPowerLawCoeffs { " + coeffs + " }");
    const double want = 2084*std::pow(G_/2, -0.9)/1400;
    expectEverywhere(*m, [&](double) { return want; }, p);
  }
  {
    // the rule in a strain rate half of OpenFOAM's: |tau| = eta(G/2) G/2 = rho nu G
    auto m = model("transportModel granularPowerLaw; granularPowerLawCoeffs { " + coeffs +
                   " strainRateFactor 0.5; }");
    const double want = 0.5*2084*std::pow(0.5*G_/2, -0.9)/1400;
    expectEverywhere(*m, [&](double) { return want; }, p);
  }
  {
    // gammaDot = 0: the floor and the cap
    G_ = 0;
    auto m = model("transportModel granularPowerLaw; granularPowerLawCoeffs { " + coeffs + " }");
    expectEverywhere(*m, [&](double) { return std::min(1e3, 2084*std::pow(1e-3/2, -0.9)/1400); }, p);
  }
}

TEST_F(ViscosityModels, GranularPowerLawInInertialNumber) {
  auto& p = gMesh->pressure(Foam::dimPressure, -100, 9000);  // negative near the bottom
  auto m = model(
      "transportModel granularPowerLaw; granularPowerLawCoeffs { K K [1 -1 -1 0 0 0 0] 30; alpha 0.8;"
      " variable I; IRef 0.01; dP dP [0 1 0 0 0 0 0] 1.8e-4; rhoP rhoP [1 -3 0 0 0 0 0] 1400;"
      " rho rho [1 -3 0 0 0 0 0] 1400; gammaDotMin gammaDotMin [0 0 -1 0 0 0 0] 1e-3;"
      " nuMax nuMax [0 2 -1 0 0 0 0] 1e3; }");
  expectEverywhere(*m, [&](double pa) {
    const double pG = std::max(pa, 0.0);
    const double IInv = std::sqrt(pG/1400)/(G_*1.8e-4);     // (I/IRef)^-alpha = (IRef/I)^alpha
    return std::min(1e3, 30*std::pow(0.01*IInv, 0.8)/1400);  // 0 where p <= 0
  }, p);
}

// How often `what` occurs in `text`.
std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

TEST_F(ViscosityModels, GranularPowerLawWarnsOnceWhereTheStressFallsWithTheRate) {
  // alpha > 1 (Table 1: 1.07-1.11): tau ~ gammaDot^(1 - alpha) falls with the rate (Eq. 2),
  // ill-posed; said once per run, not per time step or re-read, and not for alpha <= 1.
  gMesh->pressure(Foam::dimPressure, 4000, 0);
  for (const char* alpha : {"1.1", "0.9", "1"}) {
    const std::string text =
        std::string("transportModel granularPowerLaw; granularPowerLawCoeffs { K K [1 -1 -1 0 0 0 0] 1807; alpha ") +
        alpha + "; rho rho [1 -3 0 0 0 0 0] 1400; gammaDotMin gammaDotMin [0 0 -1 0 0 0 0] 1e-3;"
        " nuMax nuMax [0 2 -1 0 0 0 0] 1e3; }";
    ::testing::internal::CaptureStdout();
    {
      auto m = model(text);
      for (int step = 0; step < 3; ++step) m->correct();
      EXPECT_TRUE(m->read(FoamTestMesh::dict(text)));
      m->correct();
    }
    const std::string log = ::testing::internal::GetCapturedStdout();
    if (std::string(alpha) == "1.1") {
      EXPECT_EQ(occurrences(log, "ill-posed"), 1u) << log;
      EXPECT_EQ(occurrences(log, "alpha = 1.1 > 1"), 1u) << log;
      EXPECT_NE(log.find("granularPowerLawCoeffs"), std::string::npos) << "the dictionary is not named: " << log;
    } else {
      EXPECT_EQ(occurrences(log, "ill-posed"), 0u) << "alpha = " << alpha << ": " << log;
    }
  }
}

TEST_F(ViscosityModels, UnknownLawAndBadCoefficientsNameTheKey) {
  gMesh->pressure(Foam::dimPressure, 1000, 0);
  struct Case { std::string text, key; };
  const Case cases[] = {
      {"rho 1400; " + muIDict("muS 0.7;"), "mu2"},  // muS > mu2
      {"rho 1400; " + muIDict("I0 -0.1;"), "I0"},
      {"rho 1400; " + muIDict("c c [1 -1 -2 0 0 0 0] -5;"), "c"},
      {muIDict(""), "rho"},  // no density anywhere
      {"rho 1400; " + muIDict("nuMin nuMin [0 2 -1 0 0 0 0] 1e4;"), "nuMax"},
      {"rho 1400; " + muIDict("gammaDotMin gammaDotMin [0 0 -1 0 0 0 0] 0;"), "gammaDotMin"},
      {"rho 1400; " + muIDict("pMin pMin [1 -1 -2 0 0 0 0] -1;"), "pMin"},
      {"rho 1400; " + muIDict("dP dP [0 1 0 0 0 0 0] 0;"), "dP"},
      {"transportModel granularPowerLaw; granularPowerLawCoeffs { K K [1 -1 -1 0 0 0 0] -1; alpha 1;"
       " rho 1400; gammaDotMin 1e-3; nuMax 1; }", "K"},
      {"transportModel granularPowerLaw; granularPowerLawCoeffs { K K [1 -1 -1 0 0 0 0] 1; alpha 1;"
       " variable eta; rho 1400; gammaDotMin 1e-3; nuMax 1; }", "variable"},
  };
  for (const Case& c : cases) {
    const std::string what = errorOf(c.text);
    ASSERT_FALSE(what.empty()) << "no FatalIOError for: " << c.text;
    EXPECT_NE(what.find(c.key), std::string::npos) << what;
    EXPECT_NE(what.find("Coeffs"), std::string::npos) << "the dictionary is not named: " << what;
  }
  // a dimension mistake in the user's dictionary fails at start-up (OpenFOAM's reader)
  EXPECT_FALSE(errorOf("rho 1400; " + muIDict("c c [0 2 -2 0 0 0 0] 5;")).empty());
  // an unknown law lists the known ones, ours among them
  const std::string unknown = errorOf("transportModel muJ;");
  EXPECT_NE(unknown.find("muJ"), std::string::npos) << unknown;
}

}  // namespace
