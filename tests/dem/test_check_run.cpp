// `wetgran-dem check` and `wetgran-dem run` agree (issue 17 item 6): a configuration
// that check passes, run starts; one that run refuses, check refuses with the same
// message and the same exit status 2 (docs/configuration.md). A refused or failed
// start leaves nothing in the run folder, so that the same command can be given again.
// The commands run as child processes of the real binary.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem/app/progressMeter.hpp"
#include "dem/app/runDriver.hpp"
#include "dem/config/configReader.hpp"
#include "tests/dem/test_io_folder.hpp"

namespace fs = std::filesystem;
using namespace wetgran::dem;
using wetgran::dem::testing::freshFolder;

namespace {

// A small dry cell (a 30 degree sector) with `line` added to its table `table`.
std::string smallCell(const std::string& table, const std::string& line) {
  std::string text = R"(name = "check-run"
threads = 1
[cell]
split_radius_mm = 30
outer_radius_mm = 40
fill_height_mm = 8
[protocol]
max_settle_time_s = 0.01
shear_duration_s = 0.01
[output]
snapshots = false
[averaging]
online = false
)";
  const std::string header = "[" + table + "]\n";
  const std::size_t at = text.find(header);
  if (at == std::string::npos) return text + header + line + "\n";
  return text.insert(at + header.size(), line + "\n");
}

struct Result {
  int status = -1;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `wetgran-dem ARGS` with stdout discarded and stderr captured.
Result command(const std::string& args, const fs::path& scratch) {
  const fs::path err = scratch / "stderr.txt";
  const std::string line = std::string(WETGRAN_DEM_EXE) + " " + args + " >/dev/null 2>" + err.string();
  const int raw = std::system(line.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.err = slurp(err);
  return r;
}

struct Case {
  const char* name;
  const char* table;    // the table of the bad key
  const char* line;     // the bad key
  const char* message;  // part of the message both commands print
};

class CheckAndRunAgree : public ::testing::TestWithParam<Case> {};

TEST_P(CheckAndRunAgree, SameMessageExitTwoAndNothingWritten) {
  const Case& c = GetParam();
  const fs::path dir = freshFolder(std::string("checkrun_") + c.name);
  const fs::path config = dir / "bad.toml";
  std::ofstream(config) << smallCell(c.table, c.line);
  const fs::path out = dir / "run";

  const Result check = command("check " + config.string(), dir);
  const Result run = command("run " + config.string() + " --out " + out.string() + " --stop-after-steps 1", dir);
  EXPECT_EQ(check.status, 2) << check.err;
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(check.err.find(c.message), std::string::npos) << check.err;
  EXPECT_EQ(check.err, run.err);
  EXPECT_NE(check.err.find("bad.toml:"), std::string::npos) << "names the file and line: " << check.err;
  EXPECT_FALSE(fs::exists(out)) << "a refused start wrote into " << out;
  // The same command again gets the same answer, not "already holds a run".
  const Result again = command("run " + config.string() + " --out " + out.string() + " --stop-after-steps 1", dir);
  EXPECT_EQ(again.err, run.err);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Issue17, CheckAndRunAgree,
    ::testing::Values(
        // run refused these with exit 1 after check had passed them (issue 17 item 6)
        Case{"timeStepAboveTc10", "protocol", "time_step_s = 1e-3", "must be at most t_c/10"},
        Case{"sectorOfANanoDegree", "cell", "sector_angle_deg = 1e-9", "is too narrow"},
        Case{"radialCellOfANanometre", "averaging", "radial_cell_size_mm = 1e-9", "(r, z) cells"},
        Case{"verticalCellOfANanometre", "averaging", "vertical_cell_size_mm = 1e-9", "(r, z) cells"},
        // run accepted this and printed a negative ETA
        Case{"timeStepOf1e300", "protocol", "time_step_s = 1e-300", "steps, more than"}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// A start that fails after the checks (here: a sector no particle fits into, given to
// startRun directly, past the reader's rules) leaves no config.toml that would block
// the same command and could not be resumed.
TEST(FailedStart, WritesNothingIntoTheRunFolder) {
  const fs::path dir = freshFolder("failedStart");
  RunConfig config = configFromText(smallCell("cell", "sector_angle_deg = 30"), "small.toml");
  config.cell.sectorAngle = Angle::fromDegrees(1e-9);
  std::ostringstream quiet;
  app::DriverOptions options;
  options.out = &quiet;
  options.stopAfterSteps = 1;
  EXPECT_ANY_THROW(app::startRun(config, (dir / "fresh").string(), options));
  EXPECT_FALSE(fs::exists(dir / "fresh"));
  // In a folder that exists (and holds something of the user's), only that is left.
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "notes.txt") << "mine";
  EXPECT_ANY_THROW(app::startRun(config, (dir / "mine").string(), options));
  std::vector<fs::path> left;
  for (const auto& entry : fs::directory_iterator(dir / "mine")) left.push_back(entry.path().filename());
  EXPECT_EQ(left, std::vector<fs::path>{"notes.txt"});
  fs::remove_all(dir);
}

// An ETA beyond any int64 of seconds prints as a number, not as a negative count.
TEST(ProgressLine, HugeDurationsPrintReadably) {
  EXPECT_EQ(app::formatDuration(3725.0), "1h02m05s");
  const std::string huge = app::formatDuration(1e300);
  EXPECT_EQ(huge.find('-'), std::string::npos) << huge;
  EXPECT_EQ(huge, "1e+300s");
}

}  // namespace
