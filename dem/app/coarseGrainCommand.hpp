#pragma once
// `wetgran-dem coarse-grain RUN`: the off-line micro-macro transition. Feeds the run's
// raw snapshots (RUN/snapshots/*.h5, in time order) to the same time average that the
// on-line mode uses (dem/coarse_graining/timeAverage) and writes RUN/fields.h5 with
// its companions beside it (dem/coarse_graining/fieldsFile: --out OTHER.h5 gives
// OTHER.xdmf, OTHER.cells.csv, OTHER.shearBands.csv). Every snapshot must belong to the
// run (its run id, dem/io/runId.hpp), else nothing is written.
#include <iosfwd>
#include <string>

namespace wetgran::dem::app {

struct CoarseGrainOptions {
  std::string configPath;  // "" = the run's own config.toml; else its [averaging] etc. apply
  std::string outPath;     // "" = RUN/fields.h5
};

// Returns the number of samples averaged. Throws std::runtime_error for the user.
std::size_t coarseGrainRun(const std::string& runFolder, const CoarseGrainOptions& options,
                           std::ostream& out);

}  // namespace wetgran::dem::app
