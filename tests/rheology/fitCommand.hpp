#pragma once
// Runs the wetgran-fit command as a user would (its path is WETGRAN_FIT_EXE, set by
// tests/rheology/CMakeLists.txt), for the command-level tests: exit status and what
// it printed, both streams, kept in `log`.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace wetgran::rheology::fixtures {

inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CommandRun {
  int status = 0;
  std::string output;
};

inline CommandRun wetgranFit(const std::string& args, const std::filesystem::path& log) {
  const std::string cmd = std::string(WETGRAN_FIT_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int raw = std::system(cmd.c_str());
  CommandRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.output = slurp(log);
  return r;
}

}  // namespace wetgran::rheology::fixtures
