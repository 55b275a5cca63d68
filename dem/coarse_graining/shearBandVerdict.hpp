#pragma once
// The shear-band verdict of a run (issue 10, item 3; docs/coarse-graining.md, "Shear-band
// verdict"): from the time-averaged fields, did the split-bottom cell make a shear band
// (paper Fig. 6, Eq. 21)? A failed experiment is said, not hidden: the run's log, the
// fields file's /metadata and wetgran-fit, which refuses such fields, all carry it.
// Criteria, in this order (each found failure adds its sentence; the first gives the code):
//  - turnsWithOuterWall: the mass-weighted mean omega / Omega of the cells over the static
//    bottom (dem/experiments/splitBottom/staticBottomRotation.hpp: the region and the
//    threshold 0.5) exceeds the threshold: the packing slides over the bottom as a block;
//  - offSplit: the band's lowest good row, if it lies over the bottom (z within the
//    static-bottom region's top), puts R_c more than 2 d_P from the split r_s: the bottom
//    does not hold the material near the split;
//  - leavesGap: more than half of the fitted rows put R_c outside (r_i, r_o);
//  - fitsFailed: more than half of the fitted rows failed: not converged, R_c outside
//    (r_i, r_o), W wider than the gap r_o - r_i (a band wider than the cell is none), or
//    a flat profile, |B| < minBandAmplitude (shearBand.hpp, showsBand; the same rows the
//    band's resolution code calls noBandFitted).
// A row is fitted when it holds enough cells (status != tooFewPoints: the rows above the
// free surface are not counted). Else band; notAssessed where Omega = 0 or nothing was
// measured.
#include <cstddef>
#include <limits>
#include <string>

#include "common/fieldsLayout.hpp"
#include "dem/config/parameters.hpp"

namespace wetgran::dem::cg {

struct Fields;

struct ShearBandVerdict {
  std::string code = fieldsLayout::verdict::notAssessed;  // fieldsLayout::verdict
  std::string sentence = "not assessed";                  // for the log, /metadata, wetgran-fit
  // Mean omega / Omega over the static bottom; NaN where no usable cell lies there.
  double staticBottomOmegaRatio = std::numeric_limits<double>::quiet_NaN();
  std::size_t fittedRows = 0, failedRows = 0, outsideRows = 0;  // outside: R_c not in (r_i, r_o)
  bool failed() const { return fieldsLayout::verdict::isFailure(code); }
};

// The verdict on `fields` (their cells and shear-band rows) of the cell in `config`.
ShearBandVerdict judgeShearBand(const Fields& fields, const RunConfig& config);

// The line the run and `wetgran-dem coarse-grain` print: "shear-band verdict: ..." or,
// for a failure, "WARNING: failed experiment ...".
std::string verdictLine(const ShearBandVerdict& verdict);
// Its short form for the run's final summary line: "shear band: band" or "FAILED EXPERIMENT: CODE ...".
std::string verdictSummary(const ShearBandVerdict& verdict);

}  // namespace wetgran::dem::cg
