#include "rheology/readers/rheometerCsv.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "rheology/readers/csvText.hpp"

namespace wetgran::rheology {
namespace {

struct Quantity {
  const char* name;
  std::vector<std::pair<const char*, double>> units;  // accepted unit -> factor to SI
  const char* allowed;                                 // for the error message
};

const Quantity kGammadot{"gammadot_g", {{"1/s", 1.0}, {"s^-1", 1.0}}, "[1/s] or [s^-1]"};
const Quantity kTau{"tau_g", {{"Pa", 1.0}, {"kPa", 1e3}}, "[Pa] or [kPa]"};
const Quantity kEta{"eta_g", {{"Pa s", 1.0}, {"Pa*s", 1.0}, {"Pa.s", 1.0}, {"Pas", 1.0}, {"kPa s", 1e3}},
                    "[Pa s] (also written Pa*s, Pa.s) or [kPa s]"};
const Quantity kPe{"p_e", {{"Pa", 1.0}, {"kPa", 1e3}}, "[Pa] or [kPa]"};

std::string headerError(const CsvDocument& doc, const std::string& what) {
  return doc.file.string() + ":" + std::to_string(doc.headerLine) + ": " + what;
}

}  // namespace

bool looksLikeRheometerCsv(const std::filesystem::path& file) {
  try {
    const CsvDocument doc = readCsvDocument(file);
    return std::any_of(doc.header.begin(), doc.header.end(), [](const std::string& h) {
      return splitColumnName(h).name == kGammadot.name;
    });
  } catch (const std::exception&) {
    return false;
  }
}

RheometerData readRheometerCsv(const std::filesystem::path& file) {
  const CsvDocument doc = readCsvDocument(file);
  const Quantity* quantities[] = {&kGammadot, &kTau, &kEta, &kPe};
  int column[4] = {-1, -1, -1, -1};
  double factor[4] = {1.0, 1.0, 1.0, 1.0};
  for (std::size_t c = 0; c < doc.header.size(); ++c) {
    const ColumnName col = splitColumnName(doc.header[c]);
    int q = 0;
    while (q < 4 && col.name != quantities[q]->name) ++q;
    if (q == 4) {
      throw std::runtime_error(headerError(
          doc, "unknown column '" + doc.header[c] +
                   "'; a rheometer file has gammadot_g[1/s], tau_g[Pa] and/or eta_g[Pa s], "
                   "p_e[Pa] (docs/rheology.md)"));
    }
    if (column[q] >= 0) {
      throw std::runtime_error(headerError(doc, "column '" + col.name + "' appears twice"));
    }
    if (!col.hasUnit || !col.wellFormed) {
      throw std::runtime_error(headerError(doc, "column '" + doc.header[c] +
                                                    "' needs its unit in brackets: " +
                                                    col.name + quantities[q]->allowed));
    }
    const auto& units = quantities[q]->units;
    const auto it = std::find_if(units.begin(), units.end(),
                                 [&](const auto& u) { return col.unit == u.first; });
    if (it == units.end()) {
      throw std::runtime_error(headerError(doc, "column '" + col.name + "' has unit [" + col.unit +
                                                    "]; allowed: " + quantities[q]->allowed));
    }
    column[q] = static_cast<int>(c);
    factor[q] = it->second;
  }
  if (column[0] < 0) throw std::runtime_error(headerError(doc, "column 'gammadot_g[1/s]' is missing"));
  if (column[3] < 0) throw std::runtime_error(headerError(doc, "column 'p_e[Pa]' is missing"));
  if (column[1] < 0 && column[2] < 0) {
    throw std::runtime_error(headerError(doc, "neither 'tau_g[Pa]' nor 'eta_g[Pa s]' is present"));
  }
  if (doc.rows.empty()) throw std::runtime_error(doc.file.string() + ": no data rows after the header");

  RheometerData data;
  data.file = file;
  for (const auto& row : doc.rows) {
    const auto where = [&](int q) {
      return doc.file.string() + ":" + std::to_string(row.lineNumber) + ": column '" +
             doc.header[column[q]] + "': ";
    };
    const auto value = [&](int q) {
      const double v = parseCsvNumber(doc, row, column[q]) * factor[q];
      if (!std::isfinite(v)) throw std::runtime_error(where(q) + "value is not finite");
      return v;
    };
    const double gammadot = value(0);
    if (!(gammadot > 0.0)) throw std::runtime_error(where(0) + "the shear rate must be > 0");
    const double pe = value(3);
    // p_e = 0: no external load (the paper's dry runs); then I_g is undefined (Eq. 3).
    if (!(pe >= 0.0)) throw std::runtime_error(where(3) + "the external pressure must be >= 0 (0: no load)");
    double tau = column[1] >= 0 ? value(1) : 0.0;
    double eta = column[2] >= 0 ? value(2) : 0.0;
    if (column[1] >= 0 && !(tau > 0.0)) {
      throw std::runtime_error(where(1) + "|tau_g| must be > 0 (give the magnitude)");
    }
    if (column[2] >= 0 && !(eta > 0.0)) throw std::runtime_error(where(2) + "eta_g must be > 0");
    if (column[1] < 0) tau = eta * gammadot;  // Eq. 1
    if (column[2] < 0) eta = tau / gammadot;  // Eq. 1
    // Both given: they must agree with Eq. 1 to the rounding of an export (2 %).
    if (std::abs(eta * gammadot - tau) > 0.02 * tau) {
      throw std::runtime_error(where(2) + "eta_g = " + std::to_string(eta) +
                               " disagrees with tau_g/gammadot_g = " +
                               std::to_string(tau / gammadot) + " (Eq. 1)");
    }
    data.gammadot.push_back(gammadot);
    data.tau.push_back(tau);
    data.eta.push_back(eta);
    data.pe.push_back(pe);
    data.line.push_back(row.lineNumber);
  }
  return data;
}

std::vector<PressureLevel> groupByPressure(const RheometerData& data, double relativeTolerance) {
  std::vector<std::size_t> order(data.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return data.pe[a] < data.pe[b]; });
  std::vector<PressureLevel> levels;
  double first = 0.0;
  for (std::size_t i : order) {
    if (levels.empty() || data.pe[i] > first * (1.0 + relativeTolerance)) {
      levels.emplace_back();
      first = data.pe[i];
    }
    levels.back().rows.push_back(i);
  }
  for (auto& level : levels) {
    double sum = 0.0;
    for (std::size_t i : level.rows) sum += data.pe[i];
    level.pe = sum / static_cast<double>(level.rows.size());
  }
  return levels;
}

}  // namespace wetgran::rheology
