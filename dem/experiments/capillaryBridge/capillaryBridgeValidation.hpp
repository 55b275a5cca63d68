#pragma once
// The paper's validation of the capillary law (section 3.4, Fig. 7; Willett et al.
// 2000): two equal spheres, R = 2.4 mm, gamma = 20.6 mN/m, theta = 0, bridge volumes
// 13.6, 31.3 and 74.2 nl, pulled apart at 1 mm/s from touching (s = 0) to beyond
// rupture, run through the real engine (DemEngine): one sphere glued in place, the
// other driven at constant speed (its mass is made so large that the bridge cannot
// change its velocity). Each row is the force the engine computed at that gap.
#include <vector>

#include "dem/config/parameters.hpp"

namespace wetgran::dem {

struct CapillaryValidationSetup {
  double radius = 2.4e-3;                             // [m]
  double surfaceTension = 20.6e-3;                    // [N/m]
  double contactAngle = 0.0;                          // theta [rad] (key contact_angle_deg)
  std::vector<double> bridgeVolumes = {13.6e-12, 31.3e-12, 74.2e-12};  // [m^3]
  double separationSpeed = 1e-3;                      // [m/s]
  double timeStep = 1e-5;                             // [s]
  double endGapFactor = 1.25;                         // run until s = factor * s_crit
  CapillaryLaw law = CapillaryLaw::willettSimple;
  int rowInterval = 10;                               // steps between rows
};

struct CapillaryValidationRow {
  double bridgeVolume = 0.0;  // [m^3]
  double time = 0.0;          // [s] since the start of the separation
  double gap = 0.0;           // s [m]
  double force = 0.0;         // attractive bridge force on the moving sphere [N]
  bool bridgeIntact = false;
};

std::vector<CapillaryValidationRow> runCapillaryValidation(const CapillaryValidationSetup& setup);

}  // namespace wetgran::dem
