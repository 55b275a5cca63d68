#include "rheology/readers/csvText.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wetgran::rheology {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split(const std::string& line, char delimiter) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, delimiter)) out.push_back(trim(field));
  if (!line.empty() && line.back() == delimiter) out.emplace_back();
  return out;
}

std::runtime_error fileError(const std::filesystem::path& file, std::size_t line,
                             const std::string& what) {
  return std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

CsvDocument readCsvDocument(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open '" + file.string() + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte-order mark
  // A binary file (HDF5, a picture, ...) has NUL or control bytes: say so instead of
  // reporting a confusing header error.
  const auto isControl = [](unsigned char c) { return c < 0x20 && c != '\n' && c != '\r' && c != '\t'; };
  if (std::any_of(text.begin(), text.end(), [&](char c) { return isControl(static_cast<unsigned char>(c)); })) {
    throw std::runtime_error("'" + file.string() +
                             "' is not a text CSV file (it contains binary bytes)");
  }

  CsvDocument doc;
  doc.file = file;
  std::istringstream lines(text);
  std::string raw;
  std::size_t lineNumber = 0;
  std::size_t pendingBlank = 0;  // a blank line is an error only if data follow it
  while (std::getline(lines, raw)) {
    ++lineNumber;
    const std::string line = trim(raw);
    if (line.empty()) {
      if (doc.headerLine != 0 && pendingBlank == 0) pendingBlank = lineNumber;
      continue;
    }
    if (line[0] == '#') {
      if (doc.headerLine == 0) {
        const auto eq = line.find('=');
        if (eq != std::string::npos) {
          doc.metadata[trim(line.substr(1, eq - 1))] = trim(line.substr(eq + 1));
        }
      }
      continue;
    }
    if (doc.headerLine == 0) {
      const bool comma = line.find(',') != std::string::npos;
      const bool semicolon = line.find(';') != std::string::npos;
      if (comma && semicolon) {
        throw fileError(file, lineNumber,
                        "the header mixes ',' and ';'; use one delimiter throughout");
      }
      doc.delimiter = semicolon ? ';' : ',';
      doc.header = split(line, doc.delimiter);
      doc.headerLine = lineNumber;
      continue;
    }
    if (pendingBlank != 0) {
      throw fileError(file, pendingBlank,
                      "empty line between data rows; remove it (or start it with '#')");
    }
    if (doc.delimiter == ',' && line.find(';') != std::string::npos) {
      throw fileError(file, lineNumber,
                      "row contains ';' but the header uses ','; use one delimiter throughout");
    }
    CsvRow row{lineNumber, split(line, doc.delimiter)};
    if (row.fields.size() != doc.header.size()) {
      throw fileError(file, lineNumber,
                      "row has " + std::to_string(row.fields.size()) + " fields, the header (line " +
                          std::to_string(doc.headerLine) + ") has " +
                          std::to_string(doc.header.size()));
    }
    doc.rows.push_back(std::move(row));
  }
  if (doc.headerLine == 0) {
    throw std::runtime_error("'" + file.string() + "' is empty: no header line found");
  }
  // Decimal comma: only a ';' file can carry it, and only if no field uses '.'.
  if (doc.delimiter == ';') {
    bool anyComma = false, anyDot = false;
    for (const auto& row : doc.rows) {
      for (const auto& f : row.fields) {
        anyComma = anyComma || f.find(',') != std::string::npos;
        anyDot = anyDot || f.find('.') != std::string::npos;
      }
    }
    if (anyComma && anyDot) {
      throw std::runtime_error("'" + file.string() +
                               "' mixes decimal points and decimal commas; use one throughout");
    }
    doc.decimalComma = anyComma;
  }
  return doc;
}

double parseCsvNumber(const CsvDocument& doc, const CsvRow& row, std::size_t column) {
  std::string text = row.fields.at(column);
  if (doc.decimalComma) std::replace(text.begin(), text.end(), ',', '.');
  const auto fail = [&](const std::string& why) {
    return fileError(doc.file, row.lineNumber,
                     "column " + std::to_string(column + 1) + " ('" + doc.header.at(column) +
                         "'): " + why);
  };
  if (text.empty()) throw fail("empty field");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') throw fail("'" + row.fields.at(column) + "' is not a number");
  if (errno == ERANGE && std::abs(value) > 1.0) throw fail("'" + row.fields.at(column) + "' is out of range");
  return value;
}

ColumnName splitColumnName(const std::string& headerField) {
  ColumnName c;
  const std::string field = trim(headerField);
  const auto open = field.find('[');
  if (open == std::string::npos) {
    c.name = field;
    return c;
  }
  const auto close = field.find(']', open);
  c.name = trim(field.substr(0, open));
  c.hasUnit = true;
  c.unit = close == std::string::npos ? field.substr(open + 1) : trim(field.substr(open + 1, close - open - 1));
  c.wellFormed = close != std::string::npos && trim(field.substr(close + 1)).empty();
  return c;
}

}  // namespace wetgran::rheology
