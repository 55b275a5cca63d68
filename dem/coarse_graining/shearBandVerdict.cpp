#include "dem/coarse_graining/shearBandVerdict.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "dem/coarse_graining/fields.hpp"
#include "dem/experiments/splitBottom/staticBottomRotation.hpp"

namespace wetgran::dem::cg {

namespace {

namespace code = fieldsLayout::verdict;

// The band starts at the split (Fenistein & van Hecke 2003; paper Fig. 9): R_c of its
// lowest row lies within this many d_P of r_s. The validation runs (docs/validation.md:
// 30 and 20 degree sectors, dry and wet) have it within 1.2 d_P at z = 2 mm.
constexpr double splitToleranceDiameters = 2.0;

std::string mm(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g mm", metres * 1e3);
  return buffer;
}

std::string ratio(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", x);
  return buffer;
}

// Mass-weighted (phi dV) mean of omega over the usable cells whose centres lie in the
// region, divided by Omega; NaN if there are none.
double meanOmegaRatio(const Fields& f, const StaticBottomRegion& region, double minParticles) {
  double mass = 0.0, angular = 0.0;
  for (std::size_t c = 0; c < f.grid.size(); ++c) {
    if (!region.contains(f.r[c], f.z[c])) continue;
    if (!(f.count[c] >= minParticles && f.count[c] > 0.0) || !std::isfinite(f.omega[c])) continue;
    const double m = f.phi[c] * f.volume[c];
    if (!(m > 0.0)) continue;
    mass += m;
    angular += m * f.omega[c];
  }
  return mass > 0.0 ? angular / mass / f.angularVelocity : std::nan("");
}

std::string join(const std::vector<std::string>& parts) {
  std::string s;
  for (const std::string& p : parts) s += (s.empty() ? "" : "; ") + p;
  return s;
}

}  // namespace

ShearBandVerdict judgeShearBand(const Fields& f, const RunConfig& config) {
  ShearBandVerdict v;
  if (!(f.angularVelocity > 0.0)) {
    v.sentence = "not assessed: the outer wall does not turn (Omega = 0)";
    return v;
  }
  const double ri = config.cell.innerRadius, ro = config.cell.outerRadius;
  const StaticBottomRegion region = staticBottomRegion(config);
  v.staticBottomOmegaRatio = meanOmegaRatio(f, region, config.averaging.minParticles);

  const ShearBandFit* lowest = nullptr;   // lowest and highest rows with a band in the gap
  const ShearBandFit* highest = nullptr;
  const ShearBandFit* firstOutside = nullptr;
  std::size_t notConverged = 0, tooWide = 0, flat = 0;
  for (const ShearBandFit& row : f.shearBands) {
    if (row.status == ShearBandStatus::tooFewPoints) continue;
    ++v.fittedRows;
    if (row.status == ShearBandStatus::notConverged) {
      ++notConverged;
    } else if (row.status == ShearBandStatus::outsideGap) {
      ++v.outsideRows;
      if (!firstOutside) firstOutside = &row;
    } else if (row.width > ro - ri) {
      ++tooWide;
    } else if (!showsBand(row)) {
      ++flat;  // converged on a flat profile: no band (the resolution code says noBandFitted too)
    } else {
      if (!lowest) lowest = &row;
      highest = &row;
      continue;
    }
    ++v.failedRows;
  }

  std::vector<std::string> failures;
  const std::string of = std::to_string(v.fittedRows) + " rows";
  if (v.staticBottomOmegaRatio > staticBottomRotationThreshold) {
    v.code = code::turnsWithOuterWall;
    failures.push_back("no band: the material over the static bottom turns with the outer wall (omega/Omega = " +
                       ratio(v.staticBottomOmegaRatio) + " over " + describe(region) + ", r_s = " +
                       mm(config.cell.splitRadius) + "; a band keeps it near 0)");
  }
  // The band's foot: its lowest good row, if that lies in the rows over the bottom.
  const double rs = config.cell.splitRadius, d = config.material.diameter;
  if (lowest && lowest->z <= region.zMax && std::abs(lowest->centre - rs) > splitToleranceDiameters * d) {
    if (failures.empty()) v.code = code::offSplit;
    const bool inside = lowest->centre < rs;
    char off[48];
    std::snprintf(off, sizeof off, "%.3g mm (%.2g d_P)", std::abs(lowest->centre - rs) * 1e3,
                  std::abs(lowest->centre - rs) / d);
    failures.push_back("the band does not start at the split: R_c = " + mm(lowest->centre) + " at z = " +
                       mm(lowest->z) + ", " + off + (inside ? " inside" : " outside") + " r_s = " + mm(rs) +
                       " (a band starts within 2 d_P of it): the material over the " +
                       (inside ? "static bottom near the split turns with the outer wall"
                               : "rotating bottom near the split stays behind it"));
  }
  if (2 * v.outsideRows > v.fittedRows) {
    if (failures.empty()) v.code = code::leavesGap;
    failures.push_back("the band leaves the gap (" + mm(ri) + ", " + mm(ro) + ") at z = " + mm(firstOutside->z) +
                       ": R_c outside it in " + std::to_string(v.outsideRows) + " of " + of);
  } else if (2 * v.failedRows > v.fittedRows) {
    if (failures.empty()) v.code = code::fitsFailed;
    failures.push_back("band fits failed in " + std::to_string(v.failedRows) + " of " + of + " (" +
                       std::to_string(notConverged) + " not converged, " + std::to_string(v.outsideRows) +
                       " with R_c outside (" + mm(ri) + ", " + mm(ro) + "), " + std::to_string(tooWide) +
                       " wider than the gap" +
                       (flat > 0 ? ", " + std::to_string(flat) + " flat, |B| < " + ratio(minBandAmplitude) : "") +
                       ")");
  }
  if (!failures.empty()) {
    v.sentence = join(failures);
    return v;
  }
  if (!lowest) {
    v.code = code::notAssessed;
    v.sentence = "not assessed: no row of cells holds enough particles for a band fit";
    return v;
  }
  v.code = code::band;
  std::vector<std::string> parts{"band: R_c = " + mm(lowest->centre) + " at z = " + mm(lowest->z) + " to " +
                                 mm(highest->centre) + " at z = " + mm(highest->z)};
  if (v.failedRows > 0) parts.push_back("fits failed in " + std::to_string(v.failedRows) + " of " + of);
  parts.push_back(std::isnan(v.staticBottomOmegaRatio)
                      ? "the static bottom not measured (no usable cell over it)"
                      : "omega/Omega over the static bottom = " + ratio(v.staticBottomOmegaRatio));
  v.sentence = join(parts);
  return v;
}

std::string verdictLine(const ShearBandVerdict& v) {
  if (!v.failed()) return "shear-band verdict: " + v.sentence;
  return "WARNING: failed experiment (shear-band verdict " + v.code + "): " + v.sentence +
         ". These fields do not hold the split-bottom flow: wetgran-fit refuses them unless given --accept-failed-band "
         "(docs/coarse-graining.md, \"Shear-band verdict\")";
}

std::string verdictSummary(const ShearBandVerdict& v) {
  return v.failed() ? "FAILED EXPERIMENT: " + v.code + " (see the WARNING above)" : "shear band: " + v.code;
}

}  // namespace wetgran::dem::cg
