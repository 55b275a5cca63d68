#pragma once
// `wetgran-dem coarse-grain RUN`: the off-line micro-macro transition. Feeds the run's
// raw snapshots (RUN/snapshots/*.h5, in time order) to the same time average that the
// on-line mode uses (dem/coarse_graining/timeAverage) and writes RUN/fields.h5 with
// fields.xdmf and cells.csv beside it (dem/coarse_graining/fieldsFile).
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
