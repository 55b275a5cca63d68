#include "bench/benchReport.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ostream>

#include "bench/machine.hpp"

namespace wetgran::bench {
namespace {

std::string format(const char* fmt, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

}  // namespace

double ThroughputRow::medianSeconds() const { return median(seconds); }

double ThroughputRow::cpuShare() const {
  std::vector<double> share;
  for (std::size_t k = 0; k < seconds.size() && k < cpuSeconds.size(); ++k)
    share.push_back(cpuSeconds[k] / (seconds[k] * threads));
  return share.empty() ? -1.0 : median(share);
}

double ThroughputRow::particleStepsPerCpuSecond() const {
  const double t = median(cpuSeconds);
  return t > 0.0 ? double(particles) * double(steps) / t : 0.0;
}

double ThroughputRow::particleStepsPerSecond() const {
  const double t = medianSeconds();
  return t > 0.0 ? double(particles) * double(steps) / t : 0.0;
}

void timeRun(ThroughputRow& row, const std::function<void()>& work) {
  const CpuClock cpu;
  const auto t0 = std::chrono::steady_clock::now();
  work();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.seconds.push_back(wall);
  row.cpuSeconds.push_back(cpu.secondsSince());
}

const ThroughputRow* findRow(const std::vector<ThroughputRow>& rows, const std::string& system,
                             const std::string& code, int threads) {
  for (const ThroughputRow& r : rows)
    if (r.system == system && r.code == code && r.threads == threads && !r.seconds.empty())
      return &r;
  return nullptr;
}

void printThroughputTable(std::ostream& out, const std::vector<ThroughputRow>& rows) {
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %-8s %7s %7s %6s %16s %9s %9s %13s  %s\n", "system",
                "code", "threads", "N", "steps", "particle-steps/s", "ns/p-step", "cpu share",
                "p-steps/CPU-s", "runs [s]");
  out << line;
  for (const ThroughputRow& r : rows) {
    if (r.seconds.empty()) continue;
    std::string runs;
    for (double s : r.seconds) runs += format("%.2f ", s);
    const double rate = r.particleStepsPerSecond();
    std::snprintf(line, sizeof line, "%-10s %-8s %7d %7zu %6lld %16.3e %9.1f %9.2f %13.3e  %s\n",
                  r.system.c_str(), r.code.c_str(), r.threads, r.particles,
                  static_cast<long long>(r.steps), rate, 1e9 / rate, r.cpuShare(),
                  r.particleStepsPerCpuSecond(), runs.c_str());
    out << line;
  }
}

void printRatios(std::ostream& out, const std::vector<ThroughputRow>& rows,
                 const std::string& system, const std::vector<int>& threads) {
  for (int t : threads) {
    const ThroughputRow* w = findRow(rows, system, "wetgran", t);
    const ThroughputRow* l = findRow(rows, system, "LIGGGHTS", t);
    if (w && l)
      out << "  " << system << ": wetgran/LIGGGHTS at " << t << (t == 1 ? " thread" : " threads")
          << " (LIGGGHTS: " << t << " MPI process" << (t == 1 ? "" : "es") << "): "
          << format("%.2f", w->particleStepsPerSecond() / l->particleStepsPerSecond())
          << "x by wall clock"
          << (t == 1 && w->particleStepsPerCpuSecond() > 0 && l->particleStepsPerCpuSecond() > 0
                  ? ", " + format("%.2f", w->particleStepsPerCpuSecond() /
                                              l->particleStepsPerCpuSecond()) + "x by CPU time"
                  : std::string())
          << "\n";
  }
  if (threads.size() < 2) return;
  const int t0 = threads.front(), t1 = threads.back();
  for (const char* code : {"wetgran", "LIGGGHTS"}) {
    const ThroughputRow* a = findRow(rows, system, code, t0);
    const ThroughputRow* b = findRow(rows, system, code, t1);
    if (a && b)
      out << "  " << system << ": " << code << " speed-up " << t0 << " -> " << t1 << ": "
          << format("%.2f", b->particleStepsPerSecond() / a->particleStepsPerSecond()) << "x\n";
  }
}

void printWetOverDry(std::ostream& out, const std::vector<ThroughputRow>& rows, const std::string& wet,
                     const std::string& dry, const std::vector<int>& threads) {
  for (int t : threads) {
    const ThroughputRow* w = findRow(rows, wet, "wetgran", t);
    const ThroughputRow* d = findRow(rows, dry, "wetgran", t);
    if (w && d)
      out << "  wetgran " << wet << " / " << dry << " at " << t << (t == 1 ? " thread" : " threads")
          << ": " << format("%.2f", d->particleStepsPerSecond() / w->particleStepsPerSecond())
          << "x the time per particle-step\n";
  }
}

double contactsPerFreeParticle(const std::vector<dem::Mobility>& mobility,
                               const std::vector<dem::ContactRecord>& contacts) {
  std::size_t ends = 0;
  for (const dem::ContactRecord& c : contacts) {
    if (!(c.overlap > 0.0)) continue;  // an intact bridge after separation is no contact
    ends += mobility[c.i] == dem::Mobility::free;
    ends += mobility[c.j] == dem::Mobility::free;
  }
  const auto nFree = std::count(mobility.begin(), mobility.end(), dem::Mobility::free);
  return nFree ? double(ends) / double(nFree) : 0.0;
}

void printSystemFigures(std::ostream& out, const SystemFigures& f) {
  out << "  " << f.system << ": N = " << f.particles << " (" << f.freeParticles << " free, "
      << f.particles - f.freeParticles << " glued)\n";
  out << "    contacts per free particle: wetgran " << format("%.3f", f.contactsPerFreeParticle);
  if (f.liggghtsContactsPerParticle >= 0)
    out << ", LIGGGHTS " << format("%.3f", f.liggghtsContactsPerParticle);
  out << "\n    memory per particle: wetgran ";
  if (f.engineBytesPerParticle >= 0)
    out << format("%.0f", f.engineBytesPerParticle) << " B (engine's own count), ";
  out << format("%.0f", f.residentBytesPerParticle) << " B (growth of resident memory)";
  if (f.liggghtsBytesPerParticle >= 0)
    out << ", LIGGGHTS " << format("%.0f", f.liggghtsBytesPerParticle)
        << " B (its 'Memory usage' estimate)";
  out << "\n";
  if (f.rebuildsPerRun >= 0) {
    out << "    neighbour-list rebuilds per timed run: wetgran " << f.rebuildsPerRun;
    if (f.liggghtsRebuilds >= 0) out << ", LIGGGHTS " << f.liggghtsRebuilds;
    out << "\n";
  }
}

}  // namespace wetgran::bench
