// wetgran-fit: flow rules from DEM cell tables or rheometer CSV (docs/rheology.md).
//   wetgran-fit muI FIELDS.h5 [FIELDS2.h5 ...] -o OUTDIR
//   wetgran-fit friction FIELDS.h5 --fix-cohesion 0
//   wetgran-fit powerlaw rheometer.csv -o OUTDIR
//   wetgran-fit piecewise rheometer.csv --breaks 2
//   wetgran-fit table FIELDS.h5 --I-bins 12 --p-bins 6
//   wetgran-fit dimensionless RUN1/fields.h5 RUN2/fields.h5 -o OUTDIR
//   wetgran-fit carry OUTDIR/dimensionlessRule.json --target cases/targets/F35_resin.toml -o OUT
//   wetgran-fit calibrate design.csv --rheometer measured.csv -o OUTDIR
//   wetgran-fit synthesize --curve 2084,0.90,4000 --curve 3291,1.07,8000 -o curves.csv
#include <CLI/CLI.hpp>

#include <iostream>

#include "rheology/app/fitCommands.hpp"

using namespace wetgran::rheology;
using namespace wetgran::rheology::app;

namespace {

void addCommon(CLI::App* cmd, CommonOptions& o) {
  cmd->add_option("inputs", o.inputs, "fields.h5 / cells.csv (one or several runs) or one rheometer CSV")
      ->required();
  cmd->add_option("-o,--output", o.output, "output folder (created if missing)")->capture_default_str();
  auto* sel = "Point selection (DEM cells)";
  cmd->add_option("--exclude-flags", o.cells.excludeFlags,
                  "cells with any of these flag bits are left out (1 few particles, 2 slow, 4 wall, 8 not finite)")
      ->capture_default_str()->group(sel);
  cmd->add_option("--min-strain-rate", o.cells.minStrainRate, "quasi-static threshold [1/s]")
      ->capture_default_str()->group(sel);
  cmd->add_option("--min-strain-rate-fraction", o.cells.minStrainRateFraction,
                  "quasi-static threshold as a fraction of the largest strain rate")
      ->capture_default_str()->group(sel);
  cmd->add_option("--p-min", o.cells.pMin, "keep p > p-min [Pa]")->capture_default_str()->group(sel);
  cmd->add_option("--p-max", o.cells.pMax, "keep p <= p-max [Pa]")->group(sel);
  cmd->add_option("--I-min", o.cells.iMin, "keep I >= I-min")->capture_default_str()->group(sel);
  cmd->add_option("--I-max", o.cells.iMax, "keep I <= I-max")->group(sel);
  cmd->add_option("--min-count", o.cells.minCount, "keep cells with at least this many particles")
      ->capture_default_str()->group(sel);
  cmd->add_flag("--accept-failed-band", o.acceptFailedBand,
               "fit DEM fields whose shear-band verdict is a failed experiment (refused without; warned with)")
      ->group(sel);
  auto* rh = "Grain (I, muICoeffs) and rheometer data";
  cmd->add_option("--particle-diameter", o.particleDiameter,
                  "grain diameter in I [m] (default: /metadata of the cells; 1.8e-4 for rheometer data)")
      ->check(CLI::PositiveNumber)->group(rh);
  cmd->add_option("--density", o.density,
                  "density in I [kg/m^3] (default: /metadata particleDensity; 1400 bulk for rheometer data)")
      ->check(CLI::PositiveNumber)->group(rh);
  cmd->add_option("--pressure-tolerance", o.pressureTolerance, "relative spread of p_e within one level")
      ->capture_default_str()->group(rh);
  cmd->add_option("--gammadot-min", o.gammadotMin, "use rows with gammadot_g >= this [1/s]")
      ->capture_default_str()->group(rh);
  cmd->add_option("--gammadot-max", o.gammadotMax, "use rows with gammadot_g <= this [1/s]")->group(rh);
  cmd->add_option("--cells-strain-rate-factor", o.cellsStrainRateFactor,
                  "strainRateFactor written for DEM cells (their gammadot, Eq. 16, is half OpenFOAM's)")
      ->capture_default_str()->check(CLI::PositiveNumber)->group(sel);
}

std::string joinArguments(int argc, char** argv) {
  std::string s;
  for (int k = 0; k < argc; ++k) s += (k ? " " : "") + std::string(argv[k]);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"wetgran-fit: flow rules (mu(I), friction, power laws, tables) from DEM cells or rheometer data"};
  app.require_subcommand(1);

  CommonOptions common;
  common.commandLine = joinArguments(argc, argv);
  MuIOptions muI;
  FrictionOptions friction;
  PowerLawOptions powerLaw;
  PiecewiseOptions piecewise;
  MuTableOptions table;
  SynthesizeOptions synth;
  DimensionlessOptions dimensionless;
  CarryOptions carry;
  carry.commandLine = common.commandLine;
  CalibrateOptions calib;
  calib.commandLine = common.commandLine;

  auto* cMuI = app.add_subcommand("muI", "|tau| = mu(I) p + c (Jop et al. 2006) from DEM cells -> flowRule muICoeffs");
  addCommon(cMuI, common);
  cMuI->add_option("--fix-cohesion", muI.fixedCohesion, "fix c [Pa] (0 for dry material) instead of fitting it");
  const char* clampHelp = "write a fitted c < 0 as c = 0 (with a warning) instead of failing: the muI model refuses c < 0";
  cMuI->add_flag("--clamp-cohesion", muI.clampCohesion, clampHelp);
  cMuI->add_option("--residual", muI.residual, "least squares in 'mu' (|tau|/p) or 'tau' (|tau|)")
      ->capture_default_str()->check(CLI::IsMember({"mu", "tau"}));

  auto* cFriction = app.add_subcommand("friction", "|tau| = mu_m p + c (paper Fig. 10) from DEM cells");
  addCommon(cFriction, common);
  cFriction->add_option("--fix-cohesion", friction.fixedCohesion, "fix c [Pa] (0 for dry material)");
  cFriction->add_flag("--clamp-cohesion", friction.clampCohesion, clampHelp);

  auto* cPower = app.add_subcommand("powerlaw", "eta = K gammadot^-alpha per p_e level (paper Eq. 2) and eta ~ I^-alpha");
  addCommon(cPower, common);
  cPower->add_option("--gammadot-ref", powerLaw.reference, "gammaDotRef [1/s]: K is eta there")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cPower->add_option("--flow-rule-variable", powerLaw.flowRuleVariable,
                     "law written to flowRule: gammadot or I (default: gammadot for rheometer data, I for cells)")
      ->check(CLI::IsMember({"gammadot", "I"}));

  auto* cPiece = app.add_subcommand("piecewise", "piecewise power law with fitted break points (regimes of dry sand)");
  addCommon(cPiece, common);
  cPiece->add_option("--breaks", piecewise.breaks, "number of break points")->capture_default_str()->check(CLI::Range(1, 3));
  cPiece->add_option("--min-points-per-segment", piecewise.minPointsPerSegment)->capture_default_str();
  cPiece->add_option("--variable", piecewise.variable, "abscissa: gammadot or I (default: gammadot for rheometer data, I for cells)")
      ->check(CLI::IsMember({"gammadot", "I"}));

  auto* cTable = app.add_subcommand("table", "mu(I, p) table from DEM cells -> muTable");
  addCommon(cTable, common);
  cTable->add_option("--I-bins", table.iBins, "bins in I (logarithmic)")->capture_default_str();
  cTable->add_option("--p-bins", table.pBins, "bins in p (linear)")->capture_default_str();
  cTable->add_option("--table-I-min", table.iMin, "lower I edge (default: data)");
  cTable->add_option("--table-I-max", table.iMax, "upper I edge (default: data)");
  cTable->add_option("--table-p-min", table.pMin, "lower p edge [Pa] (default: data)");
  cTable->add_option("--table-p-max", table.pMax, "upper p edge [Pa] (default: data)");
  cTable->add_option("--min-bin-count", table.minCount, "cells a bin needs to stand on its own")->capture_default_str();

  auto* cDimless = app.add_subcommand(
      "dimensionless", "|tau|/p = mu(I) + cStar Bo, Bo = F_c/(p d^2), from DEM cells of several runs -> dimensionlessRule.json");
  addCommon(cDimless, common);
  cDimless->add_option("--fix-cohesion", dimensionless.fixedCohesion, "fix cStar = c d^2/F_c (0: no cohesion) instead of fitting it");

  auto* cCarry = app.add_subcommand("carry", "a dimensionless rule -> the muI flowRule of a target material (TOML)");
  cCarry->add_option("rule", carry.rule, "dimensionlessRule.json of wetgran-fit dimensionless")->required();
  cCarry->add_option("--target", carry.target, "target material, e.g. cases/targets/F35_resin.toml")->required();
  cCarry->add_option("-o,--output", carry.output, "output folder (created if missing)")->capture_default_str();

  auto* cCalib = app.add_subcommand(
      "calibrate", "DEM parameters whose flow curves match a rheometer's: response surfaces over a campaign's design -> calibration.json");
  cCalib->add_option("design", calib.design, "design table of a calibration campaign (docs/file-formats.md)")->required();
  cCalib->add_option("--rheometer", calib.rheometer, "the measured flow curves (rheometer CSV)")->required();
  cCalib->add_option("--confirm", calib.confirmation, "the confirmation run's rows (design-table format) to compare");
  cCalib->add_option("--terms", calib.terms, "response-surface terms: linear, linear+curvature, interactions, quadratic")
      ->capture_default_str();
  cCalib->add_option("--gammadot-min", calib.gammadotMin, "use measured rows with gammadot_g >= this [1/s]")->capture_default_str();
  cCalib->add_option("--gammadot-max", calib.gammadotMax, "use measured rows with gammadot_g <= this [1/s]");
  cCalib->add_option("--pressure-tolerance", calib.pressureTolerance, "relative spread of p_e within one level")
      ->capture_default_str();
  cCalib->add_option("-o,--output", calib.output, "output folder (created if missing)")->capture_default_str();

  auto* cSynth = app.add_subcommand("synthesize", "write SYNTHETIC power-law flow curves as a rheometer CSV (examples, tests)");
  cSynth->add_option("--curve", synth.curves, "K,alpha,p_e[Pa] of one curve (repeat)")->required();
  cSynth->add_option("-o,--output", synth.output, "CSV file to write")->required();
  cSynth->add_option("--points", synth.points, "points per curve")->capture_default_str();
  cSynth->add_option("--noise", synth.noise, "relative (multiplicative) noise")->capture_default_str();
  cSynth->add_option("--seed", synth.seed, "random seed (GSL MT19937)")->capture_default_str();
  cSynth->add_option("--gammadot-min", synth.gammadotMin, "[1/s]")->capture_default_str();
  cSynth->add_option("--gammadot-max", synth.gammadotMax, "[1/s]")->capture_default_str();
  cSynth->add_option("--comment", synth.comment, "extra comment line for the file header");

  CLI11_PARSE(app, argc, argv);
  try {
    if (cMuI->parsed()) runMuI(common, muI);
    else if (cFriction->parsed()) runFriction(common, friction);
    else if (cPower->parsed()) runPowerLaw(common, powerLaw);
    else if (cPiece->parsed()) runPiecewise(common, piecewise);
    else if (cTable->parsed()) runTable(common, table);
    else if (cSynth->parsed()) runSynthesize(synth);
    else if (cDimless->parsed()) runDimensionless(common, dimensionless);
    else if (cCarry->parsed()) runCarry(carry);
    else if (cCalib->parsed()) runCalibrate(calib);
  } catch (const std::exception& e) {
    std::cerr << "wetgran-fit: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
