#include "dem/app/capillaryValidationCommand.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "dem/experiments/capillaryBridge/capillaryBridgeConfig.hpp"
#include "dem/interaction/ruptureDistance.hpp"
#include "dem/interaction/willettSimple.hpp"
#include "common/atomicWrite.hpp"
#include "dem/experiments/capillaryBridge/capillaryBridgeValidation.hpp"

namespace wetgran::dem::app {

namespace fs = std::filesystem;

void capillaryValidationCommand(const std::string& configPath, const std::string& outFolder,
                                std::ostream& out) {
  const CapillaryValidationSetup setup =
      configPath.empty() ? CapillaryValidationSetup{} : loadCapillaryValidation(configPath);
  const std::vector<CapillaryValidationRow> rows = runCapillaryValidation(setup);
  fs::create_directories(outFolder);

  const double cosTheta = std::cos(setup.contactAngle);
  std::ostringstream force, rupture;
  force << "bridge_volume_nl,time_s,gap_mm,force_N,eq11_force_N,bridge_intact\n";
  rupture << "bridge_volume_nl,rupture_gap_mm,eq12_s_crit_mm,row_spacing_mm\n";
  char line[256];
  const double rowSpacing = setup.separationSpeed * setup.timeStep * setup.rowInterval;
  out << "capillary validation: R = " << setup.radius * 1e3 << " mm, gamma = " << setup.surfaceTension
      << " N/m, theta = " << setup.contactAngle * 180.0 / M_PI << " deg, " << setup.separationSpeed * 1e3
      << " mm/s\n";
  for (double volume : setup.bridgeVolumes) {
    double ruptureGap = NAN;
    double largestRelativeError = 0.0;
    for (const CapillaryValidationRow& r : rows) {
      if (r.bridgeVolume != volume) continue;
      // Eq. 11 (Willett et al. 2000), equal spheres of radius R.
      const double reference = r.bridgeIntact
          ? willettSimple(r.gap, setup.radius, setup.surfaceTension, cosTheta, volume) : 0.0;
      if (r.bridgeIntact && reference > 0) {
        largestRelativeError = std::max(largestRelativeError, std::abs(r.force - reference) / reference);
      }
      if (!r.bridgeIntact && std::isnan(ruptureGap)) ruptureGap = r.gap;
      std::snprintf(line, sizeof line, "%.6g,%.9g,%.9g,%.12g,%.12g,%d\n", volume * 1e12, r.time,
                    r.gap * 1e3, r.force, reference, r.bridgeIntact ? 1 : 0);
      force << line;
    }
    const double sCrit = ruptureDistance(setup.radius, volume, setup.contactAngle);
    std::snprintf(line, sizeof line, "%.6g,%.9g,%.9g,%.6g\n", volume * 1e12, ruptureGap * 1e3,
                  sCrit * 1e3, rowSpacing * 1e3);
    rupture << line;
    std::snprintf(line, sizeof line,
                  "  V_b = %6.2f nl: rupture at s = %.4f mm (Eq. 12: %.4f mm, rows every %.4f mm); "
                  "largest |F - Eq. 11| / Eq. 11 = %.2e\n",
                  volume * 1e12, ruptureGap * 1e3, sCrit * 1e3, rowSpacing * 1e3, largestRelativeError);
    out << line;
  }
  const std::string forcePath = (fs::path(outFolder) / "capillary_force.csv").string();
  const std::string rupturePath = (fs::path(outFolder) / "rupture.csv").string();
  common::writeTextAtomically(forcePath, force.str());
  common::writeTextAtomically(rupturePath, rupture.str());
  out << "wrote " << forcePath << " (" << rows.size() << " rows) and " << rupturePath << std::endl;
}

}  // namespace wetgran::dem::app
