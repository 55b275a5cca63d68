#pragma once
// What the benchmark says about the build and the machine it ran on, so that every
// printed figure can be traced to an instruction set and a load.
#include <cstddef>
#include <string>
#include <vector>

namespace wetgran::bench {

// The widest SIMD instruction set this binary was compiled for (compile-time macros),
// and whether WETGRAN_NATIVE (-march=native) was on.
std::string compiledInstructionSet();
// The widest one this CPU offers (cpuid), for comparison with the above.
std::string cpuInstructionSet();
std::string cpuModel();          // /proc/cpuinfo "model name"
unsigned logicalCpus();
double loadAverage1min();        // /proc/loadavg, first field

// Resident set size of this process now [bytes] (/proc/self/status VmRSS).
std::size_t residentBytes();

// CPU time of this process (all threads) since construction.
class CpuClock {
 public:
  CpuClock();
  double secondsSince() const;

 private:
  double start_;
};

double median(std::vector<double> values);

}  // namespace wetgran::bench
