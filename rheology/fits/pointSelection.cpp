#include "rheology/fits/pointSelection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace wetgran::rheology {

FlowPoints FlowPoints::subset(const std::vector<std::size_t>& rows) const {
  FlowPoints out;
  out.seriesNames = seriesNames;
  for (std::size_t i : rows) {
    out.gammadot.push_back(gammadot[i]);
    out.tau.push_back(tau[i]);
    out.p.push_back(p[i]);
    out.eta.push_back(eta[i]);
    out.I.push_back(I[i]);
    out.series.push_back(series[i]);
  }
  const std::pair<const std::vector<double>*, std::vector<double>*> errors[] = {
      {&tauError, &out.tauError}, {&pError, &out.pError}, {&effectiveSamples, &out.effectiveSamples}};
  for (const auto& [from, to] : errors) {
    if (from->size() != size()) continue;
    for (std::size_t i : rows) to->push_back((*from)[i]);
  }
  return out;
}

std::string SelectionReport::describe() const {
  std::ostringstream s;
  s << kept << " of " << total << " cells selected (strain-rate threshold " << strainRateThreshold
    << " 1/s)";
  for (const auto& [reason, count] : excluded) {
    if (count > 0) s << "\n  excluded " << count << ": " << reason;
  }
  return s.str();
}

FlowPoints selectCells(const CellTable& t, const CellSelection& sel, SelectionReport& report) {
  const std::size_t n = t.size();
  enum Reason { kFlags, kNonFinite, kPressure, kQuasiStatic, kInertialNumber, kCount, kReasons };
  std::vector<std::size_t> counts(kReasons, 0);
  const auto finite = [&](std::size_t i) {
    return std::isfinite(t.gammadot[i]) && std::isfinite(t.tau[i]) && std::isfinite(t.p[i]) &&
           std::isfinite(t.eta[i]) && std::isfinite(t.I[i]);
  };
  // The quasi-static threshold is relative to the largest strain rate of the cells
  // that pass the flags, so that it follows the rotation rate of the rheometer.
  double maxRate = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if ((t.flags[i] & sel.excludeFlags) == 0 && finite(i)) maxRate = std::max(maxRate, t.gammadot[i]);
  }
  const double threshold = std::max(sel.minStrainRate, sel.minStrainRateFraction * maxRate);
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < n; ++i) {
    Reason why = kReasons;
    if (t.flags[i] & sel.excludeFlags) why = kFlags;
    else if (!finite(i)) why = kNonFinite;
    else if (!(t.p[i] > sel.pMin) || t.p[i] > sel.pMax) why = kPressure;
    else if (t.gammadot[i] < threshold) why = kQuasiStatic;
    else if (t.I[i] < sel.iMin || t.I[i] > sel.iMax) why = kInertialNumber;
    else if (t.count[i] < sel.minCount) why = kCount;
    if (why == kReasons) rows.push_back(i);
    else ++counts[why];
  }
  std::ostringstream flagText, pText, iText;
  flagText << "flags & " << sel.excludeFlags << " (1 too few particles, 2 below strain-rate threshold, "
           << "4 wall layer, 8 not finite) [--exclude-flags]";
  pText << "pressure outside " << sel.pMin << " Pa < p <= " << sel.pMax << " Pa [--p-min, --p-max]";
  iText << "I outside [" << sel.iMin << ", " << sel.iMax << "] [--I-min, --I-max]";
  report.total = n;
  report.kept = rows.size();
  report.strainRateThreshold = threshold;
  report.excluded = {{flagText.str(), counts[kFlags]},
                     {"non-finite value in an unflagged cell", counts[kNonFinite]},
                     {pText.str(), counts[kPressure]},
                     {"quasi-static: gammadot below the threshold [--min-strain-rate, "
                      "--min-strain-rate-fraction]",
                      counts[kQuasiStatic]},
                     {iText.str(), counts[kInertialNumber]},
                     {"particle count below --min-count", counts[kCount]}};
  if (rows.empty()) {
    throw std::invalid_argument("no cell is left after the point selection:\n" + report.describe());
  }
  return allCells(t).subset(rows);
}

FlowPoints allCells(const CellTable& t) {
  FlowPoints all;
  all.gammadot = t.gammadot;
  all.tau = t.tau;
  all.p = t.p;
  all.eta = t.eta;
  all.I = t.I;
  all.tauError = t.tauError;
  all.pError = t.pError;
  all.effectiveSamples = t.tauEffectiveSamples;
  all.series = t.run;
  for (const auto& run : t.runs) all.seriesNames.push_back(run.file.filename().string());
  return all;
}

FlowPoints rheometerPoints(const RheometerData& data, const std::vector<PressureLevel>& levels,
                           double grainDiameter, double bulkDensity) {
  FlowPoints out;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    std::ostringstream name;
    name << "p_e = " << levels[l].pe / 1e3 << " kPa";
    out.seriesNames.push_back(name.str());
    for (std::size_t i : levels[l].rows) {
      out.gammadot.push_back(data.gammadot[i]);
      out.tau.push_back(data.tau[i]);
      out.p.push_back(data.pe[i]);
      out.eta.push_back(data.eta[i]);
      // Eq. 3; without external load (p_e = 0) I_g is undefined (paper section 2, dry sand).
      out.I.push_back(data.pe[i] > 0.0 ? data.gammadot[i] * grainDiameter / std::sqrt(data.pe[i] / bulkDensity)
                                       : std::numeric_limits<double>::quiet_NaN());
      out.series.push_back(l);
    }
  }
  return out;
}

}  // namespace wetgran::rheology
