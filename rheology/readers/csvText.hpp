#pragma once
// The CSV dialect wetgran-fit reads (docs/rheology.md, "CSV input"): one header line
// of column names with units in brackets, `name[unit]`; ',' or ';' as delimiter
// (decided by the header; a ';' file may use the decimal comma, as spreadsheets in
// German locales write it); '#' starts a comment line, and a comment of the form
// `# key = value` before the header is kept as metadata. Blank lines are allowed
// before the header and at the end of the file, never between data rows: a row lost
// there would be lost silently.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wetgran::rheology {

struct CsvRow {
  std::size_t lineNumber = 0;  // 1-based line in the file, for error messages
  std::vector<std::string> fields;
};

struct CsvDocument {
  std::filesystem::path file;
  char delimiter = ',';
  bool decimalComma = false;  // only with ';'
  std::size_t headerLine = 0;
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
  std::map<std::string, std::string> metadata;  // from `# key = value` comments before the header
};

// Reads and splits a CSV file; checks the structure only (field counts, delimiters,
// blank lines, binary content). Throws std::runtime_error naming the file and line.
CsvDocument readCsvDocument(const std::filesystem::path& file);

// Parses one field as a floating-point number; `where` names file, line and column
// for the error message. "nan"/"inf" are accepted as numbers here; the readers decide.
double parseCsvNumber(const CsvDocument& doc, const CsvRow& row, std::size_t column);

// "gammadot_g[1/s]" -> {"gammadot_g", "1/s"}; a name without brackets has unit "".
struct ColumnName {
  std::string name;
  std::string unit;
  bool hasUnit = false;
  bool wellFormed = true;  // false for "name[unit" or "name[unit]junk"
};
ColumnName splitColumnName(const std::string& headerField);

}  // namespace wetgran::rheology
