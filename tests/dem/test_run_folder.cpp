// The files of a run belong to it (issue 17 item 4): a snapshot of another run in
// RUN/snapshots is refused by resume and by coarse-grain, a deleted sample of the
// on-line average stops resume instead of shrinking the average, --overwrite removes
// every companion of fields.h5, and `coarse-grain --out RUN/other.h5` writes its own
// companions instead of overwriting RUN/cells.csv and RUN/shearBands.csv. Every file
// of the run carries the run's id, which resume keeps.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/dem/test_io_folder.hpp"
#include "dem/app/coarseGrainCommand.hpp"
#include "dem/app/runDriver.hpp"
#include "dem/app/snapshotList.hpp"
#include "dem/config/configReader.hpp"
#include "dem/io/checkpointFile.hpp"

namespace fs = std::filesystem;
using namespace wetgran::dem;
using wetgran::dem::testing::freshFolder;

namespace {

// ~400 particles in a 30 degree sector; on-line samples at shear times 0.01, 0.02, 0.03 s.
const char* shortRun = R"(name = "run folder test"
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
snapshot_interval_s = 0.01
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

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::int64_t phaseEndStep(const fs::path& run, const std::string& phase) {
  std::ifstream log(run / "run.log");
  const std::string key = phase + " ended at step ";
  for (std::string line; std::getline(log, line);) {
    if (line.rfind(key, 0) == 0) return std::stoll(line.substr(key.size()));
  }
  return -1;
}

// What the error says, or "(no error)".
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

// One finished run ("whole") and the same configuration stopped in the shear after two
// on-line samples ("stopped"), made once; each test works on copies.
class RunFolderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(freshFolder("run_folder"));
    const RunConfig config = configFromText(shortRun, "run_folder_test.toml");
    app::DriverOptions options = quiet();
    ASSERT_EQ(app::startRun(config, (*root_ / "whole").string(), options), app::RunOutcome::finished);
    const std::int64_t settleEnd = phaseEndStep(*root_ / "whole", "settle");
    const std::int64_t shearEnd = phaseEndStep(*root_ / "whole", "shear");
    ASSERT_GT(settleEnd, 0);
    options.stopAfterSteps = settleEnd + (shearEnd - settleEnd) * 4 / 5;  // shear time ~0.024 s
    ASSERT_EQ(app::startRun(config, (*root_ / "stopped").string(), options), app::RunOutcome::stopped);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  static app::DriverOptions quiet() {
    static std::ostringstream log;
    app::DriverOptions options;
    options.out = &log;
    return options;
  }
  // A copy of one of the two runs, under a name of its own.
  static fs::path copyOf(const std::string& run, const std::string& name) {
    const fs::path to = *root_ / name;
    fs::remove_all(to);
    fs::copy(*root_ / run, to, fs::copy_options::recursive);
    return to;
  }
  // The snapshots of a run up to its checkpoint.
  static std::vector<app::SnapshotFile> snapshotsBeforeCheckpoint(const fs::path& run) {
    const std::int64_t step = io::readCheckpoint((run / "checkpoint.h5").string()).state.step;
    std::vector<app::SnapshotFile> out;
    for (const auto& f : app::listSnapshots(run / "snapshots"))
      if (f.step <= step) out.push_back(f);
    return out;
  }
  static fs::path* root_;
};
fs::path* RunFolderTest::root_ = nullptr;

}  // namespace

TEST_F(RunFolderTest, ResumeRefusesASnapshotOfAnotherRun) {
  const fs::path run = copyOf("stopped", "foreign_resume");
  const auto own = snapshotsBeforeCheckpoint(run);
  ASSERT_EQ(own.size(), 2u);  // shear times 0.01 and 0.02 s
  // A snapshot of the other run, at a step of its own before the checkpoint.
  const auto other = app::listSnapshots(*root_ / "whole" / "snapshots");
  const fs::path foreign = run / "snapshots" / ("snapshot_" + std::string(12 - std::to_string(own[0].step + 1).size(), '0') +
                                                std::to_string(own[0].step + 1) + ".h5");
  fs::copy_file(other[1].path, foreign);
  const std::string error = errorOf([&] { app::resumeRun(run.string(), quiet()); });
  EXPECT_NE(error.find(foreign.string()), std::string::npos) << error;
  EXPECT_NE(error.find("belongs to run"), std::string::npos) << error;
}

TEST_F(RunFolderTest, ResumeRefusesToAverageWithoutADeletedSample) {
  const fs::path run = copyOf("stopped", "deleted_sample");
  const auto own = snapshotsBeforeCheckpoint(run);
  ASSERT_EQ(own.size(), 2u);
  fs::remove(own[0].path);
  const std::string error = errorOf([&] { app::resumeRun(run.string(), quiet()); });
  EXPECT_NE(error.find(own[0].path.string() + " is missing"), std::string::npos) << error;
}

TEST_F(RunFolderTest, ResumeOfAnUntouchedFolderStillWorks) {
  const fs::path run = copyOf("stopped", "untouched");
  EXPECT_EQ(app::resumeRun(run.string(), quiet()), app::RunOutcome::finished);
  EXPECT_EQ(slurp(run / "cells.csv"), slurp(*root_ / "whole" / "cells.csv"));
}

TEST_F(RunFolderTest, ResumeRefusesTheConfigOfAnotherRun) {
  const fs::path run = copyOf("stopped", "foreign_config");
  fs::copy_file(*root_ / "whole" / "config.toml", run / "config.toml", fs::copy_options::overwrite_existing);
  const std::string error = errorOf([&] { app::resumeRun(run.string(), quiet()); });
  EXPECT_NE(error.find((run / "config.toml").string()), std::string::npos) << error;
  EXPECT_NE(error.find((run / "checkpoint.h5").string()), std::string::npos) << error;
}

TEST_F(RunFolderTest, CoarseGrainRefusesASnapshotOfAnotherRun) {
  const fs::path run = copyOf("whole", "foreign_coarse_grain");
  const auto own = app::listSnapshots(run / "snapshots");
  const auto other = app::listSnapshots(*root_ / "stopped" / "snapshots");
  const fs::path foreign = run / "snapshots" / "snapshot_999999999999.h5";
  fs::copy_file(other[0].path, foreign);
  std::ostringstream out;
  const std::string error = errorOf([&] {
    app::coarseGrainRun(run.string(), app::CoarseGrainOptions{"", (run / "again.h5").string()}, out);
  });
  EXPECT_NE(error.find(foreign.string()), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(run / "again.h5"));
}

TEST_F(RunFolderTest, OverwriteRemovesEveryCompanionOfTheFields) {
  const fs::path run = copyOf("whole", "overwritten");
  for (const char* name : {"fields.h5", "fields.xdmf", "cells.csv", "shearBands.csv"})
    ASSERT_TRUE(fs::exists(run / name)) << name;
  app::DriverOptions options = quiet();
  options.overwrite = true;
  options.stopAfterSteps = 5;
  ASSERT_EQ(app::startRun(configFromText(shortRun, "run_folder_test.toml"), run.string(), options),
            app::RunOutcome::stopped);
  for (const char* name : {"fields.h5", "fields.xdmf", "cells.csv", "shearBands.csv"})
    EXPECT_FALSE(fs::exists(run / name)) << name << " of the previous run survived --overwrite";
}

TEST_F(RunFolderTest, CoarseGrainToAnotherFileKeepsTheRunsTables) {
  const fs::path run = copyOf("whole", "other_fields");
  const std::string cells = slurp(run / "cells.csv"), bands = slurp(run / "shearBands.csv");
  // Another grid, so that its tables differ from the run's.
  std::string text = shortRun;
  text.replace(text.find("radial_cell_size_mm = 4"), 23, "radial_cell_size_mm = 2");
  std::ofstream(run / "coarser.toml") << text;
  std::ostringstream out;
  app::coarseGrainRun(run.string(),
                      app::CoarseGrainOptions{(run / "coarser.toml").string(), (run / "other.h5").string()}, out);
  EXPECT_EQ(slurp(run / "cells.csv"), cells) << "RUN/cells.csv no longer matches RUN/fields.h5";
  EXPECT_EQ(slurp(run / "shearBands.csv"), bands) << "RUN/shearBands.csv no longer matches RUN/fields.h5";
  EXPECT_TRUE(fs::exists(run / "other.xdmf"));
  EXPECT_TRUE(fs::exists(run / "other.cells.csv"));
  EXPECT_TRUE(fs::exists(run / "other.shearBands.csv"));
  EXPECT_NE(slurp(run / "other.cells.csv"), cells);
}

namespace {
// /metadata's runId attribute of an HDF5 file, read with the C API ("" if absent).
std::string storedRunId(const fs::path& file) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return "(unreadable)";
  std::string id;
  if (H5Aexists_by_name(f, "/metadata", "runId", H5P_DEFAULT) > 0) {
    const hid_t a = H5Aopen_by_name(f, "/metadata", "runId", H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Aget_type(a);
    if (H5Tis_variable_str(type) > 0) {
      char* text = nullptr;
      const hid_t mem = H5Tget_native_type(type, H5T_DIR_ASCEND);  // the stored UTF-8 type
      if (H5Aread(a, mem, &text) < 0) id = "(unreadable)";
      if (text) id = text;
      H5free_memory(text);
      H5Tclose(mem);
    } else {
      std::string buffer(H5Tget_size(type), '\0');
      H5Aread(a, type, buffer.data());
      id = buffer.c_str();
    }
    H5Tclose(type);
    H5Aclose(a);
  }
  H5Fclose(f);
  return id;
}
}  // namespace

TEST_F(RunFolderTest, EveryFileCarriesTheRunIdWhichResumeKeeps) {
  const fs::path run = copyOf("stopped", "ids");
  const std::string id = storedRunId(run / "checkpoint.h5");
  EXPECT_EQ(id.size(), 32u) << "checkpoint.h5 carries no run id";
  EXPECT_NE(slurp(run / "config.toml").find("run id: " + id), std::string::npos);
  EXPECT_NE(id, storedRunId(*root_ / "whole" / "checkpoint.h5")) << "two runs, one id";
  ASSERT_EQ(app::resumeRun(run.string(), quiet()), app::RunOutcome::finished);
  EXPECT_EQ(storedRunId(run / "checkpoint.h5"), id);
  EXPECT_EQ(storedRunId(run / "fields.h5"), id);
  for (const auto& f : app::listSnapshots(run / "snapshots")) EXPECT_EQ(storedRunId(f.path), id) << f.path;
}
