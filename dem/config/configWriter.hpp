#pragma once
// Writes a RunConfig back as TOML: every key of dem/config/configKeys, table by table,
// each with its unit and allowed range as a comment, no base file. This resolved text
// is the run folder's config.toml and the `config` text stored in every output file;
// reading it back gives the same RunConfig bit for bit.
#include <string>

#include "dem/config/parameters.hpp"

namespace wetgran::dem {

std::string resolvedConfigText(const RunConfig& config);

// `config` with sourceText = resolvedConfigText(config): after a change made in code
// (e.g. --threads), so that the text stored in the outputs describes the run. The
// values are not re-read: the text reads back to them bit for bit.
RunConfig withResolvedText(RunConfig config);

// docs/configuration.md's reference table (Markdown), printed by `wetgran-dem keys`.
std::string configReferenceTable();

}  // namespace wetgran::dem
