#pragma once
// Which points a fit sees. Local DEM cells are selected by documented defaults
// (docs/rheology.md, "Point selection"), every one overridable on the command line:
//  - cells with any flag of `excludeFlags` are dropped (default: all four bits: too
//    few particles, strain rate below the coarse-graining threshold, wall layer, not
//    finite);
//  - quasi-static cells: gammadot below max(minStrainRate, minStrainRateFraction x
//    the largest gammadot of the cells that passed the flags), default 0.1 %: the
//    creeping cells far from the shear band, whose eta = |tau|/gammadot is noise;
//  - the pressure window pMin < p <= pMax (default p > 0: mu and I need p > 0;
//    cohesive material can be in tension near the free surface);
//  - optional windows on I and on the particle count.
// Every exclusion is counted by reason, and the counts go into the report.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "rheology/readers/cellTable.hpp"
#include "rheology/readers/rheometerCsv.hpp"

namespace wetgran::rheology {

struct CellSelection {
  std::uint32_t excludeFlags = tooFewParticles | lowStrainRate | wallLayer | notFinite;
  double minStrainRate = 0.0;           // [1/s]
  double minStrainRateFraction = 1e-3;  // of the largest strain rate
  double pMin = 0.0;                    // [Pa], exclusive
  double pMax = std::numeric_limits<double>::infinity();  // [Pa], inclusive
  double iMin = 0.0;
  double iMax = std::numeric_limits<double>::infinity();
  double minCount = 0.0;
};

// The points of a fit, whatever their source: local cells or global measurements.
// `series` groups them for plots and per-level fits (run of a cell, p_e level of a
// rheometer row); `seriesNames` labels the groups.
struct FlowPoints {
  std::vector<double> gammadot, tau, p, eta, I;
  // Time-series errors of |tau| and p [Pa] and N_eff of |tau| (CellTable); empty when
  // the inputs carry none, NaN for a point without.
  std::vector<double> tauError, pError, effectiveSamples;
  std::vector<std::size_t> series;
  std::vector<std::string> seriesNames;
  std::size_t size() const { return tau.size(); }
  FlowPoints subset(const std::vector<std::size_t>& rows) const;
};

struct SelectionReport {
  std::size_t total = 0;
  std::size_t kept = 0;
  double strainRateThreshold = 0.0;  // the one applied [1/s]
  std::vector<std::pair<std::string, std::size_t>> excluded;  // reason, count
  std::string describe() const;      // one line per reason, for the report and stdout
};

// Every row of the table as points, unselected (series = run).
FlowPoints allCells(const CellTable& table);

// Applies `selection` to the table; each dropped cell is counted under the first
// reason that applies. Throws std::invalid_argument naming the option if no cell is left.
FlowPoints selectCells(const CellTable& table, const CellSelection& selection, SelectionReport& report);

// Rheometer rows as points: p = p_e (paper: p_g ≈ p_e since p_e ≫ rho g h), and
// I_g = gammadot_g d_P / sqrt(p_e/rho) (Eq. 3), one series per pressure level.
FlowPoints rheometerPoints(const RheometerData& data, const std::vector<PressureLevel>& levels,
                           double grainDiameter, double bulkDensity);

}  // namespace wetgran::rheology
