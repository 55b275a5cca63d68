// Large systems (issue 17 item 5): a stop request is seen within a bounded wall time
// however slow a step is (the run loop sizes its chunks from the measured step rate),
// and a configuration that needs more memory than the machine has is refused up front,
// by check and by run, with the estimate, instead of std::bad_alloc.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "dem/app/memoryEstimate.hpp"
#include "dem/app/runDriver.hpp"
#include "dem/app/stopSignal.hpp"
#include "dem/config/configReader.hpp"
#include "tests/dem/test_io_folder.hpp"

namespace fs = std::filesystem;
using namespace wetgran::dem;
using wetgran::dem::testing::freshFolder;

namespace {

// The quick preset's cell as a full ring: about 37 000 particles, whose steps on one
// thread take a few ms each, so 1000 of them (the old fixed chunk) several seconds.
const char* kRing = R"(name = "ring"
threads = 1
[cell]
inner_radius_mm = 14.7
split_radius_mm = 45
outer_radius_mm = 60
fill_height_mm = 20
sector_angle_deg = 360
rotation_frequency_hz = 0.1
[protocol]
max_settle_time_s = 0.4
shear_duration_s = 3.0
[output]
snapshots = false
progress_interval_steps = 100000
[averaging]
online = false
)";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(RunLimits, StopRequestIsHonouredWithinBoundedWallTime) {
  const fs::path dir = freshFolder("stopBounded");
  const RunConfig config = configFromText(kRing, "ring.toml");
  std::ostringstream out;
  app::DriverOptions options;
  options.out = &out;
  options.chunkSeconds = 0.25;
  app::clearStopRequest();
  app::RunOutcome outcome = app::RunOutcome::finished;
  std::chrono::steady_clock::time_point stopped;
  std::thread run([&] {
    outcome = app::startRun(config, (dir / "run").string(), options);
    stopped = std::chrono::steady_clock::now();
  });
  // The loop runs once run.log is there; let it take a few chunks, then ask it to stop.
  while (!fs::exists(dir / "run" / "run.log")) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto asked = std::chrono::steady_clock::now();
  app::requestStop();
  run.join();
  app::clearStopRequest();
  const double seconds = std::chrono::duration<double>(stopped - asked).count();
  std::cout << "stop request honoured after " << seconds << " s\n";
  EXPECT_EQ(outcome, app::RunOutcome::stopped) << out.str();
  // A chunk of about 0.25 s, one step more, and the checkpoint: well under 2 s on a
  // loaded machine; 1000 steps of this system take several seconds.
  EXPECT_LT(seconds, 2.0) << out.str();
  EXPECT_TRUE(fs::exists(dir / "run" / "checkpoint.h5"));
  fs::remove_all(dir);
}

TEST(RunLimits, MemoryEstimateRefusesWhatDoesNotFit) {
  const RunConfig config = configFromText(kRing, "ring.toml");
  const double needed = app::estimatedMemoryBytes(config);
  EXPECT_GT(app::estimatedParticleCount(config), 30000.0);
  EXPECT_EQ(app::memoryRefusal(config, std::nullopt), "");
  EXPECT_EQ(app::memoryRefusal(config, 2.0 * needed), "");
  const std::string why = app::memoryRefusal(config, 0.5 * needed);
  EXPECT_NE(why.find("needs about"), std::string::npos) << why;
  std::ostringstream perParticle;
  perParticle << "particles x " << app::bytesPerParticle << " B";
  EXPECT_NE(why.find(perParticle.str()), std::string::npos) << why;
  EXPECT_NE(why.find("WETGRAN_MEMORY_AVAILABLE"), std::string::npos) << why;
}

// The real command, with the machine's memory set to 1 MB: check and run refuse alike
// (exit 2), naming the estimate, and run writes nothing.
TEST(RunLimits, CheckAndRunRefuseAConfigurationLargerThanTheMemory) {
  const fs::path dir = freshFolder("memoryRefused");
  std::ofstream(dir / "big.toml") << kRing;
  const std::string env = "WETGRAN_MEMORY_AVAILABLE=1M ";
  const std::string exe = std::string(WETGRAN_DEM_EXE);
  const auto status = [](int raw) { return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1; };
  const int check = std::system((env + exe + " check " + (dir / "big.toml").string() + " >/dev/null 2>" +
                                 (dir / "check.err").string()).c_str());
  const int run = std::system((env + exe + " run " + (dir / "big.toml").string() + " --out " +
                               (dir / "run").string() + " --stop-after-steps 1 >/dev/null 2>" + (dir / "run.err").string()).c_str());
  EXPECT_EQ(status(check), 2) << slurp(dir / "check.err");
  EXPECT_EQ(status(run), 2) << slurp(dir / "run.err");
  EXPECT_NE(slurp(dir / "check.err").find("needs about"), std::string::npos) << slurp(dir / "check.err");
  EXPECT_EQ(slurp(dir / "check.err"), slurp(dir / "run.err"));
  EXPECT_FALSE(fs::exists(dir / "run"));
  fs::remove_all(dir);
}
