#include "rheology/readers/cellTable.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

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
  // The error columns, where either table has them, padded with NaN for the other.
  if (hasErrors() || other.hasErrors()) {
    const std::size_t mine = size() - other.size(), theirs = other.size();  // size() already counts other's rows
    const auto padded = [](std::vector<double> v, std::size_t n) {
      v.resize(n, std::numeric_limits<double>::quiet_NaN());
      return v;
    };
    for (auto column : {&CellTable::tauError, &CellTable::pError, &CellTable::tauEffectiveSamples}) {
      std::vector<double> joined = padded(this->*column, mine);
      cat(joined, padded(other.*column, theirs));
      this->*column = std::move(joined);
    }
  }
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

namespace {
std::string shown(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}
}  // namespace

std::string unphysicalCell(const CellTable& t, std::size_t i) {
  // A cell the coarse graining flagged as not finite (an empty cell: NaN eta, I) is
  // left out by the selection; every other cell must hold values a run can produce.
  if (t.flags[i] & notFinite) return "";
  const struct {
    const char* name;
    double value;
    const char* unit;
    bool magnitude;  // a stress: bounded by maxCellStress
  } columns[] = {{"gammadot", t.gammadot[i], "1/s", false}, {"tau", t.tau[i], "Pa", true},
                 {"p", t.p[i], "Pa", true},                 {"eta", t.eta[i], "Pa s", false},
                 {"I", t.I[i], "", false},                  {"mu", t.mu[i], "", false},
                 {"count", t.count[i], "", false}};
  // An error is >= 0 or, where none could be estimated, NaN.
  const std::pair<const char*, const std::vector<double>*> errors[] = {
      {"tauError", &t.tauError}, {"pError", &t.pError}, {"tauEffectiveSamples", &t.tauEffectiveSamples}};
  for (const auto& [name, column] : errors) {
    if (i < column->size() && ((*column)[i] < 0.0 || std::isinf((*column)[i]))) {
      return std::string(name) + " = " + shown((*column)[i]) + " is not a standard error (>= 0 or nan)";
    }
  }
  for (const auto& c : columns) {
    const std::string value = std::string(c.name) + " = " + shown(c.value) + (*c.unit ? " " : "") + c.unit;
    if (!std::isfinite(c.value)) return value + " is not finite in a cell not flagged 8 (not finite)";
    // |tau| (Eq. 17), p of a cell with an inertial number (Eq. 18, 20), gammadot (Eq. 16),
    // eta, I, mu and the particle count are all >= 0.
    if (c.value < 0.0) return value + " is negative; it is >= 0 in every cell the coarse graining writes";
    if (c.magnitude && c.value > maxCellStress) {
      return value + " exceeds " + shown(maxCellStress) + " Pa, beyond the stiffness of any grain";
    }
  }
  return "";
}

void requirePhysicalCells(const CellTable& t, const std::filesystem::path& file) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string why = unphysicalCell(t, i);
    if (why.empty()) continue;
    throw std::runtime_error(file.string() + ": cell " + std::to_string(i) + " (data row " +
                             std::to_string(i + 1) + ", r = " + shown(t.r[i] * 1e3) + " mm, z = " +
                             shown(t.z[i] * 1e3) + " mm): " + why +
                             "; the file is damaged or not written by wetgran-dem coarse-grain");
  }
}

std::filesystem::path fieldsFileBeside(const std::filesystem::path& csv) {
  namespace layout = fieldsLayout;
  const std::string name = csv.filename().string(), suffix = std::string(".") + layout::cellsCsvName;
  if (name == layout::cellsCsvName) return csv.parent_path() / (std::string(layout::defaultStem) + ".h5");
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return csv.parent_path() / (name.substr(0, name.size() - suffix.size()) + ".h5");
  }
  return {};
}

CellTable readCellTable(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) {
    throw std::runtime_error("input file '" + file.string() + "' does not exist");
  }
  const bool hdf5 = isHdf5File(file);
  CellTable t = hdf5 ? readCellTableHdf5(file) : readCellTableCsv(file);
  requirePhysicalCells(t, file);
  // A cells.csv carries no verdict; the fields file written with it does.
  const std::filesystem::path beside = hdf5 ? std::filesystem::path() : fieldsFileBeside(file);
  if (!beside.empty() && std::filesystem::exists(beside) && isHdf5File(beside)) {
    readShearBandVerdict(beside, t.runs.at(0));
  }
  return t;
}

}  // namespace wetgran::rheology
