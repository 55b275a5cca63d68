#pragma once
// The per-particle datasets of the HDF5 files dem/io writes (docs/file-formats.md, "DEM
// run folder"), declared once for checkpoints and snapshots: each column's dataset name,
// its stored type, the Particles array it holds, and whether a snapshot carries it (a
// checkpoint carries all of them). The same list drives the writer and the reader, so
// the two files cannot drift apart in a name or a type.
#include <string>
#include <vector>

#include "common/hdf5File.hpp"
#include "dem/core/particles.hpp"

namespace wetgran::dem::io {

// Which file a column set is for; the word also names the file in errors.
enum class ParticleFile { checkpoint, snapshot };

// Writes /particles/<column> for every column `file` carries, in the list's order.
// All arrays written must have p.size() rows.
void writeParticleColumns(common::Hdf5File& h5, const Particles& p, ParticleFile file);

// Reads them back into `p` (columns a snapshot does not carry stay empty). Throws
// naming the file if a column is missing, has another row count than /particles/id,
// or a mobility value is unknown.
void readParticleColumns(const common::Hdf5File& h5, Particles& p, ParticleFile file);

// Throws "<file>: dataset 'NAME' has R rows, expected N (corrupt checkpoint|snapshot)"
// unless rows == expected: the check every column of these files gets.
void requireRows(const common::Hdf5File& h5, const std::string& name, std::size_t rows,
                 std::size_t expected, ParticleFile file);

}  // namespace wetgran::dem::io
