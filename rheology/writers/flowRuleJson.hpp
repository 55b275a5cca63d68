#pragma once
// JSON copies of the fits (flowRule.json, muTable.json; docs/file-formats.md):
// every parameter with its standard error, the covariance, R², the data range, the
// point selection, and where the data came from.
#include <nlohmann/json.hpp>

#include "rheology/fits/fitResult.hpp"
#include "rheology/fits/muTable.hpp"

namespace wetgran::rheology {

nlohmann::json fitToJson(const FitResult& fit, bool withResiduals = false);
nlohmann::json muTableToJson(const MuTable& table);

}  // namespace wetgran::rheology
