// On-line and off-line coarse graining agree: a small run with averaging.online
// writes RUN/fields.h5 at its end; `coarse-grain RUN` recomputes the same fields from
// the saved snapshots, and the two cells.csv tables are identical. A run folder
// without snapshots is refused with a message naming the folder. Both print the same
// shear-band verdict.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/dem/test_io_folder.hpp"
#include "dem/app/coarseGrainCommand.hpp"
#include "dem/app/runDriver.hpp"
#include "dem/coarse_graining/fieldsFile.hpp"
#include "dem/config/configReader.hpp"

namespace fs = std::filesystem;
using namespace wetgran::dem;
using wetgran::dem::testing::freshFolder;

namespace {

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const char* averagedRun = R"(name = "cg test"
threads = 1
[cell]
split_radius_mm = 30
outer_radius_mm = 40
fill_height_mm = 8
sector_angle_deg = 30
rotation_frequency_hz = 0.5
[protocol]
max_settle_time_s = 0.02
shear_duration_s = 0.03
[output]
snapshot_start_s = 0.01
snapshot_interval_s = 0.005
vtk_interval_s = 0.03
progress_interval_steps = 100000
[averaging]
online = true
start_s = 0.01
end_s = 0.03
interval_s = 0.01
radial_cell_size_mm = 4
vertical_cell_size_mm = 4
)";

}  // namespace

TEST(CoarseGrainCommand, OfflineFromSnapshotsEqualsOnline) {
  const fs::path root = freshFolder("coarse_grain");
  const fs::path run = root / "run";
  std::ostringstream log;
  app::DriverOptions quiet;
  quiet.out = &log;
  ASSERT_EQ(app::startRun(configFromText(averagedRun, "cg_test.toml"), run.string(), quiet),
            app::RunOutcome::finished);
  ASSERT_TRUE(fs::exists(run / "fields.h5")) << log.str();
  const std::string online = slurp(run / "cells.csv");
  ASSERT_FALSE(online.empty());

  fs::create_directories(root / "offline");
  std::ostringstream out;
  // Snapshots come every 0.005 s; the average takes only those on its 0.01 s grid.
  const std::size_t samples = app::coarseGrainRun(
      run.string(), app::CoarseGrainOptions{"", (root / "offline" / "fields.h5").string()}, out);
  EXPECT_EQ(samples, 3u);  // 0.01, 0.02, 0.03 s
  EXPECT_EQ(slurp(root / "offline" / "cells.csv"), online);
  // The same shear-band verdict on-line and off-line (issue 10, item 3): one line in the
  // run's log and in coarse-grain's output, and in the run's final summary line.
  const cg::ShearBandVerdict onlineVerdict = cg::readFields((run / "fields.h5").string()).verdict;
  const std::string verdict = cg::verdictLine(onlineVerdict);
  EXPECT_EQ(cg::readFields((root / "offline" / "fields.h5").string()).verdict.sentence,
            onlineVerdict.sentence);
  EXPECT_NE(log.str().find(verdict + "\n"), std::string::npos) << log.str();
  EXPECT_NE(out.str().find(verdict + "\n"), std::string::npos) << out.str();
  const std::string last = log.str().substr(log.str().rfind("\n", log.str().size() - 2) + 1);
  EXPECT_EQ(last.rfind("done: step ", 0), 0u) << last;
  EXPECT_NE(last.find("; " + cg::verdictSummary(onlineVerdict) + "\n"), std::string::npos) << last;
  fs::remove_all(root);
}

TEST(CoarseGrainCommand, WarningsOfTheAveragingAreSaidInTheLogAndTheOutput) {
  // Issue 10, items 3-4: centre-in-volume cells of one diameter count whole particles
  // (phi above 0.74) and cannot resolve the young band; the run log, the coarse-grain
  // command and /metadata of fields.h5 all say it, in the same words.
  std::string text = averagedRun;
  const std::string cells = "radial_cell_size_mm = 4\nvertical_cell_size_mm = 4";
  text.replace(text.find(cells), cells.size(),
               "radial_cell_size_mm = 2\nvertical_cell_size_mm = 2\nkernel = \"centre_in_volume\"");
  const fs::path root = freshFolder("coarse_grain_warnings");
  const fs::path run = root / "run";
  std::ostringstream log;
  app::DriverOptions quiet;
  quiet.out = &log;
  ASSERT_EQ(app::startRun(configFromText(text, "cg_test.toml"), run.string(), quiet), app::RunOutcome::finished);
  const std::vector<std::string> warnings = cg::readFields((run / "fields.h5").string()).warnings;
  ASSERT_FALSE(warnings.empty()) << log.str();
  std::ostringstream out;
  app::coarseGrainRun(run.string(), app::CoarseGrainOptions{"", (root / "again.h5").string()}, out);
  for (const std::string& w : warnings) {
    EXPECT_NE(log.str().find("warning: fields: " + w), std::string::npos) << log.str();
    EXPECT_NE(slurp(run / "run.log").find("warning: fields: " + w), std::string::npos);
    EXPECT_NE(out.str().find("warning: fields: " + w), std::string::npos) << out.str();
  }
  fs::remove_all(root);
}

TEST(CoarseGrainCommand, FolderWithoutSnapshotsIsRefused) {
  const fs::path root = freshFolder("coarse_grain_empty");
  std::ofstream(root / "config.toml") << "name = \"empty\"\n";
  std::ostringstream out;
  try {
    app::coarseGrainRun(root.string(), app::CoarseGrainOptions{}, out);
    FAIL() << "coarse-grained nothing";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find((root / "snapshots").string()), std::string::npos)
        << error.what();
  }
  fs::remove_all(root);
}
