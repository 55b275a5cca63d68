#include "rheology/readers/cellTable.hpp"

#include <cmath>
#include <stdexcept>

namespace wetgran::rheology {

const std::vector<std::string>& cellTableColumns() {
  static const std::vector<std::string> columns(fieldsLayout::tableColumns.begin(),
                                                fieldsLayout::tableColumns.end());
  return columns;
}

void CellTable::append(const CellTable& other) {
  const std::size_t runOffset = runs.size();
  const auto cat = [](std::vector<double>& a, const std::vector<double>& b) {
    a.insert(a.end(), b.begin(), b.end());
  };
  cat(r, other.r);
  cat(z, other.z);
  cat(phi, other.phi);
  cat(gammadot, other.gammadot);
  cat(tau, other.tau);
  cat(p, other.p);
  cat(eta, other.eta);
  cat(I, other.I);
  cat(mu, other.mu);
  cat(count, other.count);
  flags.insert(flags.end(), other.flags.begin(), other.flags.end());
  for (std::size_t k : other.run) run.push_back(k + runOffset);
  runs.insert(runs.end(), other.runs.begin(), other.runs.end());
}

namespace {
double sharedAttribute(const CellTable& t, std::optional<double> CellTable::Run::*member,
                       const char* name) {
  std::optional<double> value;
  std::string firstFile;
  for (const auto& run : t.runs) {
    const auto& v = run.*member;
    if (!v) continue;
    if (!value) {
      value = v;
      firstFile = run.file.string();
    } else if (std::abs(*v - *value) > 1e-9 * std::abs(*value)) {
      throw std::runtime_error("runs disagree on /metadata attribute '" + std::string(name) +
                               "': " + firstFile + " has " + std::to_string(*value) + ", " +
                               run.file.string() + " has " + std::to_string(*v) +
                               "; fit one material at a time");
    }
  }
  if (!value) {
    throw std::runtime_error("no input file has the /metadata attribute '" + std::string(name) +
                             "'; give it on the command line");
  }
  return *value;
}
}  // namespace

double CellTable::particleDiameter() const {
  return sharedAttribute(*this, &Run::particleDiameter, "particleDiameter");
}
double CellTable::particleDensity() const {
  return sharedAttribute(*this, &Run::particleDensity, "particleDensity");
}

CellTable readCellTable(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) {
    throw std::runtime_error("input file '" + file.string() + "' does not exist");
  }
  return isHdf5File(file) ? readCellTableHdf5(file) : readCellTableCsv(file);
}

}  // namespace wetgran::rheology
