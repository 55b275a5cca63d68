#include "rheology/calibration/designTable.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "rheology/readers/csvText.hpp"

namespace wetgran::rheology {

std::vector<std::string> DesignTable::factorNames() const {
  std::vector<std::string> names;
  for (const auto& f : factors) names.push_back(f.name);
  return names;
}

namespace {

std::runtime_error error(const std::filesystem::path& file, std::size_t line, const std::string& what) {
  return std::runtime_error(file.string() + (line ? ":" + std::to_string(line) : std::string()) + ": " + what +
                            " (docs/file-formats.md, \"Calibration design table\")");
}

DesignFactor parseFactor(const std::filesystem::path& file, const std::string& name, const std::string& value) {
  DesignFactor f;
  f.name = name;
  std::istringstream in(value);
  char comma = 0;
  if (!(in >> f.low >> comma >> f.high) || comma != ',' || !std::isfinite(f.low) || !std::isfinite(f.high) ||
      !(f.low < f.high)) {
    throw error(file, 0, "'# factor." + name + " = " + value + "': need 'LOW, HIGH' or 'LOW, HIGH, log' with LOW < HIGH");
  }
  // an optional third field: the scale the factor is coded on
  std::string scale;
  if (in >> comma) {
    std::getline(in, scale);
    scale.erase(0, scale.find_first_not_of(" \t"));
    scale.erase(scale.find_last_not_of(" \t\r") + 1);
    if (comma != ',' || (scale != "log" && scale != "linear")) {
      throw error(file, 0, "'# factor." + name + " = " + value + "': the third field is the scale, 'linear' or 'log'");
    }
  }
  f.logScale = scale == "log";
  if (f.logScale && !(f.low > 0.0)) {
    throw error(file, 0, "'# factor." + name + " = " + value + "': a log scale needs LOW > 0");
  }
  return f;
}

}  // namespace

DesignTable readDesignTable(const std::filesystem::path& file) {
  const CsvDocument doc = readCsvDocument(file);
  DesignTable t;
  t.file = file;
  std::vector<std::string> header;
  for (const auto& h : doc.header) header.push_back(splitColumnName(h).name);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw error(file, doc.headerLine, "no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  // factors in the order of the x_ columns, each with its box from the comments
  std::vector<std::size_t> xColumns;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c].rfind("x_", 0) != 0) continue;
    const std::string name = header[c].substr(2);
    const auto box = doc.metadata.find("factor." + name);
    if (box == doc.metadata.end()) {
      throw error(file, doc.headerLine, "column x_" + name + " has no '# factor." + name + " = LOW, HIGH' above the header");
    }
    t.factors.push_back(parseFactor(file, name, box->second));
    xColumns.push_back(c);
  }
  if (t.factors.empty()) throw error(file, doc.headerLine, "no factor columns x_NAME");
  const std::size_t cName = column("name"), cPe = column("p_e"), cK = column("K"), cKe = column("K_se"),
                    cA = column("alpha"), cAe = column("alpha_se");
  for (const auto& r : doc.rows) {
    DesignRow row;
    row.line = r.lineNumber;
    row.name = r.fields[cName];
    row.pe = parseCsvNumber(doc, r, cPe);
    row.x.resize(static_cast<Eigen::Index>(xColumns.size()));
    for (std::size_t j = 0; j < xColumns.size(); ++j) {
      row.x(static_cast<Eigen::Index>(j)) = parseCsvNumber(doc, r, xColumns[j]);
      if (!(std::abs(row.x(static_cast<Eigen::Index>(j))) <= 1.0 + 1e-9)) {
        throw error(file, r.lineNumber, "x_" + t.factors[j].name + " = " + r.fields[xColumns[j]] +
                                            ": a coded factor lies in [-1, 1]");
      }
    }
    row.K = parseCsvNumber(doc, r, cK);
    row.KError = parseCsvNumber(doc, r, cKe);
    row.alpha = parseCsvNumber(doc, r, cA);
    row.alphaError = parseCsvNumber(doc, r, cAe);
    if (!(row.pe > 0.0) || !std::isfinite(row.pe)) throw error(file, r.lineNumber, "p_e must be finite and > 0");
    if (!(row.K > 0.0) || !std::isfinite(row.K)) throw error(file, r.lineNumber, "K must be finite and > 0");
    if (!std::isfinite(row.alpha)) throw error(file, r.lineNumber, "alpha must be finite");
    if (!(row.KError >= 0.0) || !(row.alphaError >= 0.0) || !std::isfinite(row.KError) ||
        !std::isfinite(row.alphaError)) {
      throw error(file, r.lineNumber, "K_se and alpha_se must be finite and >= 0");
    }
    t.rows.push_back(std::move(row));
  }
  if (t.rows.empty()) throw error(file, 0, "no design rows");
  return t;
}

}  // namespace wetgran::rheology
