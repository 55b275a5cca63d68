#pragma once
// The fit report: report.md with the parameter tables and the plots as SVG files
// beside it, like the paper's figures: |tau|(p) (Fig. 10), mu(I), eta(I) (Figs. 11-12,
// local cells), eta_g(gammadot_g) (Fig. 2) and eta_g(I_g) (Fig. 3) for rheometer data.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "rheology/fitResult.hpp"
#include "rheology/pointSelection.hpp"

namespace wetgran::rheology {

// One SVG each. `fits` may be empty (data only); a fit's `note` labels its curve.
// A fit whose law does not match the plot is ignored.
std::string plotShearStressOverPressure(const FlowPoints& points, const std::vector<FitResult>& fits);
std::string plotFrictionOverInertialNumber(const FlowPoints& points, const FitResult& muI);
std::string plotViscosityOverInertialNumber(const FlowPoints& points, const std::vector<FitResult>& fits,
                                            const FitResult* muI, const std::string& title);
std::string plotViscosityOverStrainRate(const FlowPoints& points, const std::vector<FitResult>& fits,
                                        const std::string& title);

// Markdown table of one fit: parameters ± standard errors, R², points, data range.
std::string fitMarkdown(const FitResult& fit);

struct Report {
  std::string title;
  std::string commandLine;
  std::vector<std::string> inputs;
  std::string selection;  // SelectionReport::describe() or a note for rheometer data
  std::vector<FitResult> fits;
  std::vector<std::pair<std::string, std::string>> plots;  // file name, SVG text
  std::vector<std::string> outputs;                        // other files written, for the list
  std::vector<std::string> warnings;                       // fits outside the models' ranges
};

// Writes report.md and the SVGs into `folder`, each atomically.
void writeReport(const std::filesystem::path& folder, const Report& report);

}  // namespace wetgran::rheology
