#pragma once
// calibration.json, what `wetgran-fit calibrate` found (docs/file-formats.md,
// "calibration.json"): the factors and their box, per p_e level the surfaces of ln K and
// alpha (terms, coefficients, scatter), the measured power law and the design's range,
// the proposed point (coded and physical, with standard errors and the covariance), the
// directions the data cannot separate, the closest design point, the limits, and, when
// a confirmation run is given, its K and alpha against the prediction. The workflow
// reads `parameters` to configure the confirmation run (workflow/calibration.smk).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "rheology/calibration/calibration.hpp"
#include "rheology/calibration/designTable.hpp"

namespace wetgran::rheology {

// `confirmation`: the confirmation run's rows (one per level, its viscometer's K, alpha).
nlohmann::json calibrationJson(const CalibrationResult& result, const std::optional<DesignTable>& confirmation,
                               const std::string& commandLine);

}  // namespace wetgran::rheology
