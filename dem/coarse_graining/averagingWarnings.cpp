#include "dem/coarse_graining/averagingWarnings.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace wetgran::dem::cg {

namespace {

std::string mm(double metres) {
  std::ostringstream s;
  s.precision(3);
  s << metres * 1e3;
  return s.str();
}

std::string percent(double fraction) { return std::to_string(static_cast<long>(std::lround(fraction * 100.0))); }

// The averaging as the user wrote it ([averaging] kernel, kernel_width_mm).
std::string kernelDescription(const CoarseGrainingParameters& a) {
  switch (a.kernel) {
    case AveragingKernel::centreInVolume: return "kernel = \"centre_in_volume\"";
    case AveragingKernel::gauss: return "kernel = \"gauss\" of width " + mm(a.kernelWidth) + " mm";
    case AveragingKernel::lucy: return "kernel = \"lucy\" of cut-off " + mm(a.kernelWidth) + " mm";
  }
  return "";
}

// Rows whose band the grid does not resolve (bandResolution.hpp).
std::string bandWarning(const Fields& f, const CoarseGrainingParameters& a) {
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k < f.bandResolution.size() && k < f.shearBands.size(); ++k)
    if (f.bandResolution[k].status == bandUnresolved) rows.push_back(k);
  if (rows.empty()) return "";
  double worst = 1.0, narrowest = f.shearBands[rows.front()].width;
  std::ostringstream at;
  for (std::size_t k : rows) {
    worst = std::min(worst, f.bandResolution[k].centreStrainRateRatio);
    narrowest = std::min(narrowest, f.shearBands[k].width);
    at << (k == rows.front() ? "" : ", ") << mm(f.shearBands[k].z);
  }
  return "the averaging does not resolve the shear band at z = " + at.str() + " mm: the fitted W (down to " +
         mm(narrowest) + " mm) is too narrow for " + mm(f.grid.radialSize()) + " mm radial cells with " +
         kernelDescription(a) + ", so gammadot at the band centre is up to " + percent(1.0 - worst) +
         " % low there (eta high, I low); /shearBand WCorrected holds W with the averaging blur "
         "removed; smaller radial cells resolve it (docs/coarse-graining.md, \"Resolution of the band\")";
}

// Cells whose solid fraction exceeds the densest packing.
std::string solidFractionWarning(const Fields& f, const CoarseGrainingParameters& a) {
  std::size_t cells = 0, highest = 0;
  for (std::size_t c = 0; c < f.phi.size(); ++c) {
    if (!(f.phi[c] > densestPacking)) continue;
    if (cells == 0 || f.phi[c] > f.phi[highest]) highest = c;
    ++cells;
  }
  if (cells == 0) return "";
  std::ostringstream s;
  s.precision(3);
  s << "phi exceeds " << densestPacking << ", the densest packing of spheres, in " << cells << " cell(s) (up to "
    << f.phi[highest] << " at r = " << mm(f.r[highest]) << " mm, z = " << mm(f.z[highest]) << " mm) with "
    << kernelDescription(a) << " on " << mm(f.grid.radialSize()) << " x " << mm(f.grid.verticalSize())
    << " mm cells: ";
  if (a.kernel == AveragingKernel::centreInVolume)
    s << "a particle counts wholly in the cell of its centre, and in cells smaller than ~3 d_P that is counting "
         "noise, not order; use kernel = \"gauss\" (kernel_width_mm ~ d_P/2) for phi";
  else
    s << "a smooth kernel narrower than a grain (d_P = " << mm(f.particleDiameter) << " mm) still counts "
         "particles rather than their volume, and a cell thinner than a grain can hold one layer's centres "
         "(a layer at a wall); it is no bulk solid fraction: widen kernel_width_mm (~ d_P/2) or the cells for phi";
  return s.str();
}

}  // namespace

std::vector<std::string> averagingWarnings(const Fields& fields, const CoarseGrainingParameters& averaging) {
  std::vector<std::string> lines;
  for (std::string line : {bandWarning(fields, averaging), solidFractionWarning(fields, averaging)})
    if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace wetgran::dem::cg
