#include "bench/machine.hpp"

#include <time.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>

namespace wetgran::bench {

std::string compiledInstructionSet() {
#if defined(__AVX512F__)
  std::string isa = "AVX-512F";
#elif defined(__AVX2__)
  std::string isa = "AVX2";
#elif defined(__AVX__)
  std::string isa = "AVX";
#elif defined(__SSE4_2__)
  std::string isa = "SSE4.2";
#elif defined(__SSE2__)
  std::string isa = "SSE2 (x86-64 baseline)";
#else
  std::string isa = "no x86 SIMD";
#endif
#if defined(__FMA__)
  isa += " + FMA";
#endif
#if defined(WETGRAN_NATIVE_BUILD)
  isa += ", WETGRAN_NATIVE=ON (-march=native)";
#else
  isa += ", WETGRAN_NATIVE=OFF (portable x86-64)";
#endif
  return isa;
}

std::string cpuInstructionSet() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return "AVX-512F";
  if (__builtin_cpu_supports("avx2")) return "AVX2";
  if (__builtin_cpu_supports("avx")) return "AVX";
  if (__builtin_cpu_supports("sse4.2")) return "SSE4.2";
  return "SSE2";
#else
  return "not x86";
#endif
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown CPU";
}

unsigned logicalCpus() { return std::max(1u, std::thread::hardware_concurrency()); }

double loadAverage1min() {
  std::ifstream in("/proc/loadavg");
  double load = -1.0;
  in >> load;
  return load;
}

std::size_t residentBytes() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) {
      std::istringstream fields(line.substr(6));
      std::size_t kib = 0;
      fields >> kib;
      return kib * 1024;
    }
  return 0;
}

namespace {
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
}  // namespace

CpuClock::CpuClock() : start_(processCpuSeconds()) {}
double CpuClock::secondsSince() const { return processCpuSeconds() - start_; }

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t m = values.size() / 2;
  return values.size() % 2 ? values[m] : 0.5 * (values[m - 1] + values[m]);
}

}  // namespace wetgran::bench
