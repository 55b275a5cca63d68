#include "bench/liggghtsRunner.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wetgran::bench {
namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string tailOf(const std::string& path, std::size_t chars) {
  std::ifstream in(path);
  std::stringstream all;
  all << in.rdbuf();
  const std::string text = all.str();
  return text.size() > chars ? text.substr(text.size() - chars) : text;
}

// utime + stime (+ those of reaped children) of a process [s], from /proc/PID/stat.
double ownCpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  std::getline(in, text);
  const auto close = text.rfind(')');  // the command name may contain spaces
  if (close == std::string::npos) return 0.0;
  std::istringstream fields(text.substr(close + 2));
  std::string f;
  double ticks = 0;
  for (int field = 3; field <= 17 && fields >> f; ++field)
    if (field >= 14) ticks += std::stod(f);  // utime, stime, cutime, cstime
  return ticks / double(::sysconf(_SC_CLK_TCK));
}

// A process and its live children (mpirun's ranks): their CPU time [s].
double treeCpuSeconds(pid_t pid) {
  double cpu = ownCpuSeconds(pid);
  std::ifstream children("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) +
                         "/children");
  for (pid_t child; children >> child;) cpu += ownCpuSeconds(child);
  return cpu;
}

}  // namespace

bool passiveWaiting() {
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  if (!policy) return false;
  std::string p(policy);
  for (char& c : p) c = char(std::tolower(static_cast<unsigned char>(c)));
  return p == "passive";
}

std::optional<std::string> findExecutable(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

LiggghtsLog readLiggghtsLog(const std::string& logPath) {
  std::ifstream in(logPath);
  if (!in) throw std::runtime_error(logPath + ": cannot open the LIGGGHTS log");
  LiggghtsLog log;
  bool sawLoop = false;
  int cnColumn = -1;       // column of "cnavg" in the current thermo block
  double lastCn = -1;
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> w = words(line);
    if (w.empty()) continue;
    // "Loop time of 32.7 on 1 procs for 3000 steps with 50000 atoms, ..."
    if (w.size() >= 12 && w[0] == "Loop" && w[1] == "time" && w[2] == "of") {
      log.loopSeconds = std::stod(w[3]);
      log.processes = std::stoi(w[5]);
      log.steps = std::stol(w[8]);
      log.atoms = std::stol(w[11]);
      log.contactsPerParticle = lastCn;
      sawLoop = true;
      cnColumn = -1;
    } else if (w.size() >= 6 && w[0] == "Memory" && w[1] == "usage") {
      log.memoryMbytesPerProcess = std::stod(w[5]);  // "... per processor = M Mbytes"
    } else if (w.size() >= 5 && w[0] == "Neighbor" && w[1] == "list" && w[2] == "builds") {
      log.neighbourBuilds = std::stol(w[4]);
    } else if (w[0] == "Step") {
      cnColumn = -1;
      for (std::size_t c = 0; c < w.size(); ++c)
        if (w[c] == "cnavg" || w[c] == "c_cnavg") cnColumn = static_cast<int>(c);
    } else if (cnColumn >= 0 && static_cast<int>(w.size()) > cnColumn &&
               std::isdigit(static_cast<unsigned char>(w[0][0]))) {
      try {
        lastCn = std::stod(w[cnColumn]);
      } catch (const std::exception&) {
        // a line of another kind that happens to start with a digit
      }
    }
  }
  if (!sawLoop) throw std::runtime_error(logPath + ": no 'Loop time of' line (did the run finish?)");
  return log;
}

LiggghtsLog runLiggghts(const LiggghtsJob& job) {
  const auto liggghts = findExecutable("liggghts");
  if (!liggghts) throw std::runtime_error("liggghts is not on PATH");
  std::vector<std::string> args;
  if (job.processes > 1) {
    const auto mpirun = findExecutable("mpirun");
    if (!mpirun) throw std::runtime_error("mpirun is not on PATH (needed for 2 processes)");
    // Open MPI refuses to run as root without the flag; it is harmless otherwise.
    args = {*mpirun, "--allow-run-as-root", "-np", std::to_string(job.processes)};
    // With OMP_WAIT_POLICY=passive wetgran's idle threads sleep instead of spinning; the
    // MPI counterpart is to yield while waiting, so both codes are run alike.
    if (passiveWaiting()) args.insert(args.end(), {"--mca", "mpi_yield_when_idle", "1"});
  }
  args.insert(args.end(), {*liggghts, "-in", job.input, "-log", job.logFile, "-echo", "none"});
  for (const auto& [name, value] : job.variables) args.insert(args.end(), {"-var", name, value});
  const std::string screen = job.workDir + "/" + job.logFile + ".screen";

  const auto started = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    const int fd = ::open(screen.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ::chdir(job.workDir.c_str()) != 0) ::_exit(127);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  // Sample the CPU time of the process tree while it runs, so that the CPU time of the
  // timed loop alone (its last loopSeconds of wall clock) can be told apart from set-up
  // and the untimed steps: on a shared machine that is the fair 1-process figure.
  std::vector<std::pair<double, double>> samples;  // (wall since start, CPU seconds)
  for (;;) {
    siginfo_t info{};
    if (::waitid(P_PID, id_t(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid)
      break;
    samples.emplace_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
        treeCpuSeconds(pid));
    ::usleep(20000);
  }
  int status = 0;
  struct rusage usage {};
  // wait4 also counts the MPI ranks that mpirun waited for.
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("LIGGGHTS failed (" + args.front() + " -in " + job.input +
                             " in " + job.workDir + "); the end of its output:\n" +
                             tailOf(screen, 1500));
  LiggghtsLog log = readLiggghtsLog(job.workDir + "/" + job.logFile);
  const auto seconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  const double cpuTotal = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  log.cpuShare = cpuTotal / (wall * std::max(1, job.processes));
  // The loop ended just before the process did (only the timing summary follows).
  const double loopStart = wall - log.loopSeconds;
  double cpuAtStart = -1;
  for (std::size_t k = 1; k < samples.size(); ++k)
    if (samples[k - 1].first <= loopStart && loopStart <= samples[k].first) {
      const auto& [t0, c0] = samples[k - 1];
      const auto& [t1, c1] = samples[k];
      cpuAtStart = c0 + (c1 > c0 && t1 > t0 ? (c1 - c0) * (loopStart - t0) / (t1 - t0) : 0.0);
    }
  if (cpuAtStart >= 0) log.loopCpuSeconds = cpuTotal - cpuAtStart;
  return log;
}

}  // namespace wetgran::bench
