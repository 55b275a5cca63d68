#pragma once
// What every wetgran-fit subcommand shares (docs/rheology.md): the inputs read and the
// points selected (DEM cell tables or one rheometer CSV), the provenance written into
// every file, the JSON document, and the end of a command (warnings from the flow-rule
// table, the report, the summary on stdout).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rheology/app/fitCommands.hpp"
#include "rheology/fits/fitResult.hpp"
#include "rheology/fits/muOfI.hpp"
#include "rheology/fits/pointSelection.hpp"
#include "rheology/readers/cellTable.hpp"
#include "rheology/readers/rheometerCsv.hpp"
#include "rheology/writers/openFoamDictionary.hpp"
#include "rheology/writers/report.hpp"

namespace wetgran::rheology::app {

struct Inputs {
  bool rheometer = false;
  RheometerData rheo;
  std::vector<PressureLevel> levels;
  CellTable cells;
  FlowPoints points;
  std::string selection;
  std::optional<double> diameter, density;  // for I and muICoeffs
  std::vector<std::string> files;
  std::vector<std::string> warnings;  // for stderr and the report (finish)
};

// Reads and selects the inputs of one command.
Inputs load(const CommonOptions& o);

// "written by wetgran-fit VERSION / command / inputs", for dictionaries' headers.
std::string provenance(const CommonOptions& o, const Inputs& in);
// The JSON document (flowRule.json, muTable.json) before the fits are added.
nlohmann::json document(const CommonOptions& o, const Inputs& in);
// Writes the JSON and the report, prints the selection and the fits.
void finish(const CommonOptions& o, const Inputs& in, Report report, const nlohmann::json& json,
            const std::string& jsonName);

// Throws naming the command if the input is rheometer data, not DEM cells.
void requireCells(const Inputs& in, const std::string& command);
// *v, or an error naming `what` and the option that gives it.
double need(const std::optional<double>& v, const char* what, const char* option);
std::string shortNumber(double v);
// strainRateFactor of the written flow rule: 0.5 for DEM cells, none for rheometer data.
std::optional<double> strainRateFactor(const CommonOptions& o, const Inputs& in);
MuICoeffs muICoeffs(const CommonOptions& o, const Inputs& in, double muS, double mu2, double I0, double c,
                    const FitResult* fit);
// The points of pressure level g (rheometer data) or all points (cells: one group).
FlowPoints groupPoints(const Inputs& in, std::size_t g);
// "4000Pa": the suffix of a per-level flowRule file.
std::string levelName(double pe);

}  // namespace wetgran::rheology::app
