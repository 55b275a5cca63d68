#pragma once
// The coarse-grained fields file (layout: docs/file-formats.md, "Coarse-grained fields"):
// fields.h5 (HDF5: /grid, /cells flat table, /shearBand, /xdmf mesh, /metadata),
// fields.xdmf beside it (ParaView opens it directly: the cells as quadrilaterals in the
// r-z plane, x = r, y = z) and cells.csv and shearBands.csv in the same folder (the
// flat tables for the fitting layer; named after the fields file, see writeFields). All three are written to a temporary name and renamed, so a crash
// never leaves a half-written file under the final name.
#include <string>
#include <vector>

#include "dem/coarse_graining/fields.hpp"
#include "dem/config/parameters.hpp"

namespace wetgran::dem::cg {

// Writes h5Path and its companions (fieldsFilesFor): STEM.xdmf, and the tables
// STEM.cells.csv and STEM.shearBands.csv beside it, for fields.h5 cells.csv and
// shearBands.csv (common/fieldsLayout.hpp), so that another fields file in the run
// folder never overwrites the tables of fields.h5.
// Throws std::runtime_error naming the file that could not be written.
void writeFields(const std::string& h5Path, const Fields& fields, const RunConfig& config);

// Reads a fields file back (everything writeFields stores except the config text).
// Throws std::runtime_error naming the file and the missing or malformed item.
Fields readFields(const std::string& h5Path);

// The full TOML text of the run, from /metadata's `config` attribute.
std::string readFieldsConfigText(const std::string& h5Path);

// Paths of the companions writeFields puts beside h5Path.
std::string xdmfPathFor(const std::string& h5Path);
std::string csvPathFor(const std::string& h5Path);
std::string shearBandsCsvPathFor(const std::string& h5Path);
// h5Path and all three companions: what writeFields writes (and --overwrite removes).
std::vector<std::string> fieldsFilesFor(const std::string& h5Path);

}  // namespace wetgran::dem::cg
