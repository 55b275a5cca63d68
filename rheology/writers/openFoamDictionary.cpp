#include "rheology/writers/openFoamDictionary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace wetgran::rheology {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string header(const std::string& object, const std::string& provenance) {
  std::ostringstream s;
  s << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
       "  wetgran-fit: flow rule for the wetgran viscosity models (docs/file-formats.md)\n"
       "\\*---------------------------------------------------------------------------*/\n"
       "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
       "    location    \"constant\";\n    object      "
    << object << ";\n}\n// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
  std::istringstream lines(provenance);
  std::string line;
  while (std::getline(lines, line)) s << "// " << line << '\n';
  s << '\n';
  return s.str();
}

// "    name      value;   // ± se"   (plain) or with "name [dims] value" (dimensioned)
std::string entry(const std::string& name, double value, const char* dims, const FitResult* fit,
                  const std::string& what) {
  std::ostringstream s;
  std::string key = name;
  key.resize(std::max<std::size_t>(key.size() + 1, 12), ' ');
  s << "    " << key;
  if (dims) s << name << " " << dims << " ";
  s << number(value) << ";";
  std::string comment = what;
  if (fit) {
    for (const auto& p : fit->parameters) {
      if (p.name != name) continue;
      comment += std::string(comment.empty() ? "" : " ") + (p.fixed ? "(fixed)" : "+- " + number(p.standardError));
    }
  }
  if (!comment.empty()) s << "  // " << comment;
  s << '\n';
  return s.str();
}

const char* kPressureDims = "[1 -1 -2 0 0 0 0]";
const char* kLengthDims = "[0 1 0 0 0 0 0]";
const char* kDensityDims = "[1 -3 0 0 0 0 0]";
const char* kViscosityDims = "[1 -1 -1 0 0 0 0]";
const char* kRateDims = "[0 0 -1 0 0 0 0]";

std::string strainRateFactorEntry(const std::optional<double>& f) {
  if (!f) return "";
  return "    strainRateFactor " + number(*f) +
         ";  // the law's strain rate = this x OpenFOAM's (DEM cells: Eq. 16 has the 1/2)\n";
}

}  // namespace

std::string flowRuleDictionary(const std::optional<MuICoeffs>& muI,
                               const std::optional<GranularPowerLawCoeffs>& powerLaw,
                               const std::string& provenance) {
  std::ostringstream s;
  s << header("flowRule", provenance);
  if (muI) {
    s << "muICoeffs                 // |tau| = mu(I) p + c,  mu(I) = muS + (mu2 - muS)/(I0/I + 1)\n{\n"
      << entry("muS", muI->muS, nullptr, muI->fit, "")
      << entry("mu2", muI->mu2, nullptr, muI->fit, "")
      << entry("I0", muI->I0, nullptr, muI->fit, "")
      << entry("c", muI->c, kPressureDims, muI->fit, "cohesion [Pa]")
      << entry("dP", muI->dP, kLengthDims, nullptr, "grain diameter [m]")
      << entry("rhoP", muI->rhoP, kDensityDims, nullptr, "density in I [kg/m^3]")
      << strainRateFactorEntry(muI->strainRateFactor) << "}\n\n";
  }
  if (powerLaw) {
    const auto& g = *powerLaw;
    if (g.inI) {
      s << "granularPowerLawCoeffs    // eta = K (I/IRef)^-alpha,  I = gammadot dP / sqrt(p/rhoP)\n{\n"
        << "    variable    I;\n"
        << entry("K", g.K, kViscosityDims, g.fit, "eta at IRef [Pa s]")
        << entry("alpha", g.alpha, nullptr, g.fit, "")
        << entry("IRef", g.IRef, nullptr, nullptr, "")
        << entry("dP", g.dP, kLengthDims, nullptr, "grain diameter [m]")
        << entry("rhoP", g.rhoP, kDensityDims, nullptr, "density in I [kg/m^3]");
    } else {
      s << "granularPowerLawCoeffs    // eta = K (|gammadot|/gammaDotRef)^-alpha\n{\n"
        << entry("K", g.K, kViscosityDims, g.fit, "eta at gammaDotRef [Pa s]")
        << entry("alpha", g.alpha, nullptr, g.fit, "")
        << entry("gammaDotRef", g.gammaDotRef, kRateDims, nullptr, "[1/s]");
    }
    s << strainRateFactorEntry(g.strainRateFactor) << "}\n\n";
  }
  s << "// ************************************************************************* //\n";
  return s.str();
}

std::string muTableDictionary(const MuTable& t, const std::optional<double>& strainRateFactor,
                              const std::string& provenance) {
  std::ostringstream s;
  s << header("muTable", provenance);
  s << "// mu = |tau|/p of the DEM cells, binned: rows over p, columns over I.\n"
       "// Bins with too few cells were filled along their row (see muTable.json).\n\n";
  if (strainRateFactor) {
    s << "// The strain rate of I = this x OpenFOAM's (DEM cells: Eq. 16 has the 1/2);\n"
         "// granularTable takes it from here (docs/foam-solver.md).\n"
      << "strainRateFactor " << number(*strainRateFactor) << ";\n\n";
  }
  s << "I\n(\n";
  for (double v : t.I) s << "    " << number(v) << '\n';
  s << ");\n\np\n(\n";
  for (double v : t.p) s << "    " << number(v) << '\n';
  s << ");\n\nmu\n(\n";
  for (Eigen::Index a = 0; a < t.mu.rows(); ++a) {
    s << "    (";
    for (Eigen::Index b = 0; b < t.mu.cols(); ++b) s << (b ? " " : "") << number(t.mu(a, b));
    s << ")\n";
  }
  s << ");\n\n// ************************************************************************* //\n";
  return s.str();
}

namespace {
// Adds "name = value: the MODEL model needs RULE" unless ok (and value finite).
void need(std::vector<std::string>& out, const char* model, const char* name, double value, bool ok,
          const char* rule) {
  if (ok && std::isfinite(value)) return;
  out.push_back(std::string(name) + " = " + number(value) + ": the " + model + " model needs " + rule +
                (std::isfinite(value) ? "" : " (a finite number)"));
}
}  // namespace

std::vector<std::string> modelRefusals(const MuICoeffs& m) {
  std::vector<std::string> out;
  need(out, "muI", "muS", m.muS, m.muS >= 0, "muS >= 0");
  need(out, "muI", "mu2", m.mu2, m.mu2 >= m.muS, "mu2 >= muS (the friction rises with I)");
  need(out, "muI", "I0", m.I0, m.I0 > 0, "I0 > 0");
  need(out, "muI", "c", m.c, m.c >= 0, "c >= 0 [Pa]");
  need(out, "muI", "dP", m.dP, m.dP > 0, "dP > 0 [m]");
  need(out, "muI", "rhoP", m.rhoP, m.rhoP > 0, "rhoP > 0 [kg/m3]");
  if (m.strainRateFactor) {
    need(out, "muI", "strainRateFactor", *m.strainRateFactor, *m.strainRateFactor > 0, "strainRateFactor > 0");
  }
  return out;
}

std::vector<std::string> modelRefusals(const GranularPowerLawCoeffs& g) {
  std::vector<std::string> out;
  need(out, "granularPowerLaw", "K", g.K, g.K > 0, "K > 0 [Pa s]");
  need(out, "granularPowerLaw", "alpha", g.alpha, true, "alpha");
  if (g.inI) {
    need(out, "granularPowerLaw", "IRef", g.IRef, g.IRef > 0, "IRef > 0");
    need(out, "granularPowerLaw", "dP", g.dP, g.dP > 0, "dP > 0 [m]");
    need(out, "granularPowerLaw", "rhoP", g.rhoP, g.rhoP > 0, "rhoP > 0 [kg/m3]");
  } else {
    need(out, "granularPowerLaw", "gammaDotRef", g.gammaDotRef, g.gammaDotRef > 0, "gammaDotRef > 0 [1/s]");
  }
  if (g.strainRateFactor) {
    need(out, "granularPowerLaw", "strainRateFactor", *g.strainRateFactor, *g.strainRateFactor > 0,
         "strainRateFactor > 0");
  }
  return out;
}

}  // namespace wetgran::rheology
