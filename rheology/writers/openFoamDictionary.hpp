#pragma once
// Writers of the dictionaries the foam_solver models read (docs/file-formats.md,
// "Flow rules"): `flowRule` with muICoeffs and/or granularPowerLawCoeffs, and
// `muTable`. Dimensioned entries carry OpenFOAM dimension sets
// [kg m s K mol A cd], so a unit mistake fails at start-up of the case.
#include <optional>
#include <string>
#include <vector>

#include "rheology/fits/fitResult.hpp"
#include "rheology/fits/muTable.hpp"

namespace wetgran::rheology {

struct MuICoeffs {
  double muS = 0.0, mu2 = 0.0, I0 = 0.0;
  double c = 0.0;     // cohesion [Pa]
  double dP = 0.0;    // grain diameter [m]
  double rhoP = 0.0;  // density in I [kg/m^3]
  const FitResult* fit = nullptr;  // for the ± comments, optional
  // Fitted to DEM cells: 0.5, since the cells' strain rate (paper Eq. 16) is half of
  // OpenFOAM's sqrt(2)|symm(grad U)| (docs/file-formats.md, "How foam_solver reads
  // them"); unset (model default 1) for rheometer data.
  std::optional<double> strainRateFactor;
};

struct GranularPowerLawCoeffs {
  double K = 0.0;            // [Pa s] at gammaDotRef (or at IRef)
  double alpha = 0.0;
  double gammaDotRef = 1.0;  // [1/s]
  const FitResult* fit = nullptr;
  // `variable I;`: eta = K (I/IRef)^-alpha, with dP and rhoP for I (paper Fig. 3, 11-12).
  bool inI = false;
  double IRef = 1.0, dP = 0.0, rhoP = 0.0;
  std::optional<double> strainRateFactor;  // as in MuICoeffs
};

// The coefficients the foam_solver models refuse at start-up, one line each ("c = -0.79:
// the muI model needs c >= 0 [Pa]"); empty when the model accepts them. The same bounds
// as foam_solver/viscosityModels/muI/muI.C and granularPowerLaw/granularPowerLaw.C
// (readCoeffs), and finite numbers: wetgran-fit writes no rule a model refuses.
std::vector<std::string> modelRefusals(const MuICoeffs& muI);
std::vector<std::string> modelRefusals(const GranularPowerLawCoeffs& powerLaw);

// `provenance`: comment lines (command, inputs, version) put under the header.
std::string flowRuleDictionary(const std::optional<MuICoeffs>& muI,
                               const std::optional<GranularPowerLawCoeffs>& powerLaw,
                               const std::string& provenance);

// `strainRateFactor`: the ratio of the strain rate in the table's I to OpenFOAM's (DEM
// cells: 0.5), written as the table's key `strainRateFactor`, which granularTable reads.
std::string muTableDictionary(const MuTable& table, const std::optional<double>& strainRateFactor,
                              const std::string& provenance);

}  // namespace wetgran::rheology
