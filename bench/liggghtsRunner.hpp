#pragma once
// Runs the Debian `liggghts` binary on the peer inputs and reads its log, so that the
// benchmark can print LIGGGHTS' throughput measured in the same run as wetgran's.
#include <optional>
#include <string>
#include <vector>

namespace wetgran::bench {

// OMP_WAIT_POLICY=passive is set: idle OpenMP threads sleep rather than spin (then
// LIGGGHTS' MPI ranks are told to yield while idle, mpi_yield_when_idle).
bool passiveWaiting();

// Full path of an executable found on PATH, or nothing.
std::optional<std::string> findExecutable(const std::string& name);

// What the last `run` of a LIGGGHTS log says.
struct LiggghtsLog {
  double loopSeconds = 0;     // the last "Loop time of T on P procs for S steps with N atoms"
  int processes = 0;
  long steps = 0;
  long atoms = 0;
  double memoryMbytesPerProcess = 0;  // the last "Memory usage per processor = M Mbytes"
  double contactsPerParticle = -1;    // the last thermo row's "cnavg" column (-1: none)
  long neighbourBuilds = -1;          // the last "Neighbor list builds = B"
  // Filled by runLiggghts: CPU time / (wall time x processes) of the whole process.
  double cpuShare = -1;
  // CPU time of the timed loop alone [s], from samples of the process tree (-1: unknown).
  double loopCpuSeconds = -1;
};

// Parses a log written by `liggghts -log FILE`; throws if it has no "Loop time of".
LiggghtsLog readLiggghtsLog(const std::string& logPath);

struct LiggghtsJob {
  std::string workDir;           // holds the input and the data file; outputs go here
  std::string input;             // e.g. "in.bench" (relative to workDir)
  std::vector<std::pair<std::string, std::string>> variables;  // -var NAME VALUE
  std::string logFile;           // relative to workDir
  int processes = 1;             // > 1 runs under mpirun
};

// Runs the job with the screen output sent to logFile + ".screen"; throws with the
// tail of that output if LIGGGHTS fails.
LiggghtsLog runLiggghts(const LiggghtsJob& job);

}  // namespace wetgran::bench
