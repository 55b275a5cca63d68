#pragma once
// `wetgran-dem capillary-validation [CONFIG] --out DIR`: the paper's Fig. 7 test run
// through the engine (dem/experiments/capillaryBridge/capillaryBridgeValidation), written as CSV:
//   DIR/capillary_force.csv  bridge_volume_nl,time_s,gap_mm,force_N,eq11_force_N,bridge_intact
//                            (force the engine computed, and Eq. 11 at the same gap)
//   DIR/rupture.csv          bridge_volume_nl,rupture_gap_mm,eq12_s_crit_mm,row_spacing_mm
//                            (first gap at which the bridge is gone, Eq. 12's s_crit)
#include <iosfwd>
#include <string>

namespace wetgran::dem::app {

// configPath "" = the paper's setup. Throws for the user on bad input or unwritable DIR.
void capillaryValidationCommand(const std::string& configPath, const std::string& outFolder,
                                std::ostream& out);

}  // namespace wetgran::dem::app
