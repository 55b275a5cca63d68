#pragma once
// Global rheometer measurements (paper section 2): gammadot_g = U_i/b, tau_g = F_t,o/A_o
// or eta_g = |tau_g|/gammadot_g (Eq. 1), at an external pressure p_e. The CSV header
// convention is in docs/rheology.md ("Rheometer CSV"): columns
//   gammadot_g[1/s], tau_g[Pa] and/or eta_g[Pa s], p_e[Pa]
// (kPa allowed for stresses; both or either of tau_g and eta_g).
#include <cstddef>
#include <filesystem>
#include <vector>

namespace wetgran::rheology {

struct RheometerData {
  std::filesystem::path file;
  std::vector<double> gammadot;  // [1/s]
  std::vector<double> tau;       // |tau_g| [Pa]
  std::vector<double> eta;       // [Pa s]
  std::vector<double> pe;        // external pressure [Pa]; 0 = no external load
  std::vector<std::size_t> line; // line of each row in the file
  std::size_t size() const { return gammadot.size(); }
};

// Reads and checks a rheometer CSV: units, finite and positive values, consistency of
// tau_g and eta_g where both are given. Throws std::runtime_error naming file, line
// and column; no row is skipped.
RheometerData readRheometerCsv(const std::filesystem::path& file);

// True if the header of `file` names rheometer columns (gammadot_g, ...).
bool looksLikeRheometerCsv(const std::filesystem::path& file);

// Rows measured at one external pressure.
struct PressureLevel {
  double pe = 0.0;                 // mean p_e of the rows [Pa]
  std::vector<std::size_t> rows;   // indices into RheometerData
};

// Groups rows by p_e: values within `relativeTolerance` of the level's first value
// belong to one level (a load set to 4 kPa reads 3.98-4.03 kPa). Sorted by p_e.
std::vector<PressureLevel> groupByPressure(const RheometerData& data, double relativeTolerance);

}  // namespace wetgran::rheology
