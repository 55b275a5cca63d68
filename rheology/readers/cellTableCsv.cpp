// Reader of cells.csv (docs/file-formats.md): the per-cell table as CSV with the
// header r,z,phi,gammadot,tau,p,eta,I,mu,count,flags (any order; a unit in brackets
// is allowed and then checked). `# particleDiameter = ...` and
// `# particleDensity = ...` comments before the header play the part of /metadata.
#include <cmath>
#include <stdexcept>

#include "rheology/readers/cellTable.hpp"
#include "rheology/readers/csvText.hpp"

namespace wetgran::rheology {
namespace {

// SI unit of each column, as it may appear in brackets.
const char* siUnit(const std::string& column) {
  if (column == "r" || column == "z") return "m";
  if (column == "gammadot") return "1/s";
  if (column == "tau" || column == "p") return "Pa";
  if (column == "eta") return "Pa s";
  return "-";
}

std::optional<double> metadataNumber(const CsvDocument& doc, const std::string& key) {
  const auto it = doc.metadata.find(key);
  if (it == doc.metadata.end()) return std::nullopt;
  try {
    std::size_t used = 0;
    const double v = std::stod(it->second, &used);
    if (used != it->second.size()) throw std::invalid_argument(key);
    return v;
  } catch (const std::exception&) {
    throw std::runtime_error(doc.file.string() + ": metadata comment '" + key + " = " +
                             it->second + "' is not a number");
  }
}

}  // namespace

CellTable readCellTableCsv(const std::filesystem::path& file) {
  const CsvDocument doc = readCsvDocument(file);
  const auto& names = cellTableColumns();
  std::vector<int> columnOf(names.size(), -1);
  for (std::size_t c = 0; c < doc.header.size(); ++c) {
    const ColumnName col = splitColumnName(doc.header[c]);
    std::size_t k = 0;
    while (k < names.size() && names[k] != col.name) ++k;
    if (k == names.size()) {
      throw std::runtime_error(file.string() + ":" + std::to_string(doc.headerLine) +
                               ": unknown column '" + doc.header[c] +
                               "'; a cell table has r,z,phi,gammadot,tau,p,eta,I,mu,count,flags");
    }
    if (columnOf[k] >= 0) {
      throw std::runtime_error(file.string() + ":" + std::to_string(doc.headerLine) +
                               ": column '" + col.name + "' appears twice");
    }
    if (!col.wellFormed || (col.hasUnit && col.unit != siUnit(col.name))) {
      throw std::runtime_error(file.string() + ":" + std::to_string(doc.headerLine) +
                               ": column '" + doc.header[c] + "' must be in [" +
                               siUnit(col.name) + "]");
    }
    columnOf[k] = static_cast<int>(c);
  }
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (columnOf[k] < 0) {
      throw std::runtime_error(file.string() + ":" + std::to_string(doc.headerLine) +
                               ": column '" + names[k] + "' is missing");
    }
  }

  CellTable t;
  std::vector<double>* columns[] = {&t.r,  &t.z,   &t.phi, &t.gammadot, &t.tau,  &t.p,
                                    &t.eta, &t.I, &t.mu,  &t.count};
  for (const auto& row : doc.rows) {
    for (std::size_t k = 0; k < 10; ++k) columns[k]->push_back(parseCsvNumber(doc, row, columnOf[k]));
    const double flags = parseCsvNumber(doc, row, columnOf[10]);
    if (!(flags >= 0.0 && flags <= 4294967295.0 && flags == std::floor(flags))) {
      throw std::runtime_error(file.string() + ":" + std::to_string(row.lineNumber) +
                               ": column 'flags' must be a non-negative integer, got '" +
                               row.fields[columnOf[10]] + "'");
    }
    t.flags.push_back(static_cast<std::uint32_t>(flags));
  }
  t.run.assign(t.size(), 0);
  CellTable::Run run;
  run.file = file;
  run.particleDiameter = metadataNumber(doc, "particleDiameter");
  run.particleDensity = metadataNumber(doc, "particleDensity");
  if (doc.metadata.count("version")) run.version = doc.metadata.at("version");
  t.runs.push_back(run);
  return t;
}

}  // namespace wetgran::rheology
