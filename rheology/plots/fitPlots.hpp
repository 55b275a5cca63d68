#pragma once
// The plots of the fit report, like the paper's figures: |tau|(p) (Fig. 10), mu(I),
// eta(I) (Figs. 11-12, local cells), eta_g(gammadot_g) (Fig. 2) and eta_g(I_g) (Fig. 3)
// for rheometer data. Which fit draws which curve is its flow-rule row's business
// (rheology/fits/flowRules.hpp), not a comparison of law names here.
#include <string>
#include <vector>

#include "rheology/fits/fitResult.hpp"
#include "rheology/fits/pointSelection.hpp"

namespace wetgran::rheology {

// One SVG each. `fits` may be empty (data only); a fit's `note` labels its curve.
// A fit whose law does not match the plot is ignored.
std::string plotShearStressOverPressure(const FlowPoints& points, const std::vector<FitResult>& fits);
std::string plotFrictionOverInertialNumber(const FlowPoints& points, const FitResult& muI);
std::string plotViscosityOverInertialNumber(const FlowPoints& points, const std::vector<FitResult>& fits,
                                            const FitResult* muI, const std::string& title);
std::string plotViscosityOverStrainRate(const FlowPoints& points, const std::vector<FitResult>& fits,
                                        const std::string& title);

}  // namespace wetgran::rheology
