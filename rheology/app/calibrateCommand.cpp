// wetgran-fit calibrate (docs/calibration.md): reads a calibration campaign's design
// table and the measured flow curves, fits the surrogate, finds the best point and its
// uncertainty (rheology/calibration/calibration.hpp), writes OUTDIR/calibration.json and
// says the result in a few lines on stdout.
#include <iomanip>
#include <iostream>

#include "common/atomicWrite.hpp"
#include "rheology/app/fitCommands.hpp"
#include "rheology/calibration/calibration.hpp"
#include "rheology/calibration/designTable.hpp"
#include "rheology/readers/rheometerCsv.hpp"
#include "rheology/writers/calibrationJson.hpp"

namespace wetgran::rheology::app {

void runCalibrate(const CalibrateOptions& o) {
  const DesignTable design = readDesignTable(o.design);
  const RheometerData measured = readRheometerCsv(o.rheometer);
  CalibrationOptions options;
  options.terms = parseSurfaceTerms(o.terms);
  options.gammadotMin = o.gammadotMin;
  options.gammadotMax = o.gammadotMax;
  options.pressureTolerance = o.pressureTolerance;
  const CalibrationResult result = calibrate(design, measured, options);
  std::optional<DesignTable> confirmation;
  if (!o.confirmation.empty()) confirmation = readDesignTable(o.confirmation);
  const nlohmann::json j = calibrationJson(result, confirmation, o.commandLine);
  const auto file = o.output / "calibration.json";
  common::writeTextAtomically(file.string(), j.dump(2) + "\n", common::MissingFolder::create);

  std::cout << std::setprecision(4) << "calibrate: " << design.rows.size() << " design rows, "
            << result.levels.size() << " p_e levels, " << result.measuredPoints << " measured points; surrogate '"
            << o.terms << "'\n";
  for (std::size_t q = 0; q < result.factors.size(); ++q) {
    const auto i = static_cast<Eigen::Index>(q);
    std::cout << "  " << result.factors[q].name << " = " << result.best.physical(i);
    if (result.atEdge[q]) std::cout << "  (at the box's edge: bounded there, no standard error)\n";
    else std::cout << " +- " << std::sqrt(result.covariancePhysical(i, i)) << "\n";
  }
  for (std::size_t q = 0; q < result.levels.size(); ++q) {
    const auto& l = result.levels[q];
    std::cout << "  p_e = " << l.pe << " Pa: K = " << result.best.K[q] << " +- " << result.best.KError[q]
              << " Pa s, alpha = " << result.best.alpha[q] << " +- " << result.best.alphaError[q]
              << " (measured K = " << l.measuredK << ", alpha = " << l.measuredAlpha << ")\n";
  }
  std::cout << "  rms of ln eta: " << result.best.rmsLogEta << " (closest design point " << result.closestDesignName
            << ": " << result.closestDesignPoint.rmsLogEta << ")\n";
  for (const auto& d : result.directions) {
    if (d.separated) continue;
    std::cout << "  not separated by the data: the direction";
    for (std::size_t q = 0; q < result.factors.size(); ++q)
      std::cout << " " << std::showpos << d.coded(static_cast<Eigen::Index>(q)) << std::noshowpos << " x_"
                << result.factors[q].name;
    std::cout << " (standard deviation " << d.standardDeviation << " in coded units)\n";
  }
  for (const auto& limit : result.limits) std::cout << "  LIMIT: " << limit << "\n";
  if (j.contains("confirmation")) {
    std::cout << "  confirmation run: rms of ln eta " << j["confirmation"]["rmsLnEta"].get<double>() << "\n";
  }
  std::cout << "calibrate: " << file.string() << "\n";
}

}  // namespace wetgran::rheology::app
