#pragma once
// The subcommands of wetgran-fit (docs/rheology.md): each reads its inputs, selects
// points, fits, and writes flowRule / muTable, the JSON copy and the report into the
// output folder. Options are filled by the CLI11 parser in wetgranFit.cpp.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rheology/fits/muTable.hpp"
#include "rheology/fits/pointSelection.hpp"

namespace wetgran::rheology::app {

struct CommonOptions {
  std::vector<std::filesystem::path> inputs;
  std::filesystem::path output = ".";
  std::string commandLine;
  CellSelection cells;
  // Rheometer data: grain diameter and bulk density for I_g (Eq. 3; paper: F35,
  // d_P = 0.18 mm, rho = 1400 kg/m^3), grouping and window of the shear rates.
  std::optional<double> particleDiameter, density;
  double pressureTolerance = 0.05;
  double gammadotMin = 0.0, gammadotMax = 1e300;
  // DEM cells: their strain rate (paper Eq. 16, with the 1/2) is half of OpenFOAM's,
  // so their flow rules carry strainRateFactor 0.5 (docs/file-formats.md).
  double cellsStrainRateFactor = 0.5;
  // DEM fields whose shear-band verdict is a failed experiment (docs/coarse-graining.md)
  // are refused; with this they are fitted, with a warning on stderr and in the report.
  bool acceptFailedBand = false;
};

struct MuIOptions {
  std::optional<double> fixedCohesion;
  bool clampCohesion = false;  // write a fitted c < 0 as 0 (with a warning) instead of failing
  std::string residual = "mu";  // "mu" or "tau"
};
struct FrictionOptions {
  std::optional<double> fixedCohesion;
  bool clampCohesion = false;  // as MuIOptions::clampCohesion
};
struct PowerLawOptions {
  double reference = 1.0;  // gammaDotRef [1/s]
  std::string flowRuleVariable;  // "gammadot" or "I"; "" = gammadot for rheometer data, I for cells
};
struct PiecewiseOptions {
  std::size_t breaks = 2;
  std::size_t minPointsPerSegment = 4;
  std::string variable;  // "" = gammadot for rheometer data, I for cells
};
// wetgran-fit dimensionless (rheology/app/scaleCommands.cpp): mu(I, Bo) of pooled runs.
struct DimensionlessOptions {
  std::optional<double> fixedCohesion;  // cStar fixed instead of fitted
};
// wetgran-fit carry: a dimensionless rule to a target material's muI flowRule.
struct CarryOptions {
  std::filesystem::path rule, target, output = ".";
  std::string commandLine;
};
// wetgran-fit calibrate (rheology/app/calibrateCommand.cpp): a campaign's design table
// against a rheometer CSV -> calibration.json (rheology/calibration/calibration.hpp).
struct CalibrateOptions {
  std::filesystem::path design, rheometer, confirmation, output = ".";
  std::string terms = "linear+curvature";
  double gammadotMin = 0.0, gammadotMax = 1e300, pressureTolerance = 0.05;
  std::string commandLine;
};
struct SynthesizeOptions {
  std::vector<std::string> curves;  // "K,alpha,pe"
  std::filesystem::path output;
  std::size_t points = 30;
  double noise = 0.05;
  unsigned long seed = 1;
  double gammadotMin = 0.4, gammadotMax = 200.0;
  std::string comment;
};

void runMuI(const CommonOptions& common, const MuIOptions& options);
void runFriction(const CommonOptions& common, const FrictionOptions& options);
void runPowerLaw(const CommonOptions& common, const PowerLawOptions& options);
void runPiecewise(const CommonOptions& common, const PiecewiseOptions& options);
void runTable(const CommonOptions& common, const MuTableOptions& options);
void runSynthesize(const SynthesizeOptions& options);
void runDimensionless(const CommonOptions& common, const DimensionlessOptions& options);
void runCarry(const CarryOptions& options);
void runCalibrate(const CalibrateOptions& options);

}  // namespace wetgran::rheology::app
