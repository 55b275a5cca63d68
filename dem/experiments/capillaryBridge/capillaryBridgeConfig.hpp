#pragma once
// The TOML file of `wetgran-dem capillary-validation` (cases/dem/capillary_validation.toml):
// the paper's two-sphere test of the capillary law (section 3.4, Fig. 7), one table
// [capillary_validation] whose keys fill CapillaryValidationSetup. Validated like a run
// configuration: wrong type, out of range or unknown key -> ConfigError naming the
// file, line, key and allowed range.
#include <string>

#include "dem/experiments/capillaryBridge/capillaryBridgeValidation.hpp"

namespace wetgran::dem {

// Reads `path`; every key is optional (defaults: the paper's values).
CapillaryValidationSetup loadCapillaryValidation(const std::string& path);

// The keys, for docs/configuration.md (`wetgran-dem keys`).
std::string capillaryValidationReferenceTable();

}  // namespace wetgran::dem
