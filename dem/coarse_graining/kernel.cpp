#include "dem/coarse_graining/kernel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace wetgran::dem::cg {

namespace {
// Beyond 5 standard deviations a Gaussian holds < 3e-7 of its mass; the normalisation
// hands that back to the cells inside the support.
constexpr double gaussSupportInWidths = 5.0;
}  // namespace

const char* kernelName(AveragingKernel kind) {
  switch (kind) {
    case AveragingKernel::centreInVolume: return "centreInVolume";
    case AveragingKernel::gauss: return "gauss";
    case AveragingKernel::lucy: return "lucy";
  }
  return "unknown";
}

std::optional<AveragingKernel> kernelFromName(const std::string& name) {
  for (AveragingKernel k : {AveragingKernel::centreInVolume, AveragingKernel::gauss, AveragingKernel::lucy})
    if (name == kernelName(k)) return k;
  return std::nullopt;
}

Kernel::Kernel(AveragingKernel kind, double width) : kind_(kind), width_(width) {
  if (kind_ != AveragingKernel::centreInVolume && !(width_ > 0.0)) {
    std::ostringstream msg;
    msg << "coarse graining: averaging.kernel_width_mm = " << width_ * 1e3 << " is not allowed for the "
        << kernelName(kind_) << " kernel (must be > 0)";
    throw std::invalid_argument(msg.str());
  }
}

Kernel Kernel::fromConfig(const RunConfig& config) {
  return Kernel(config.averaging.kernel, config.averaging.kernelWidth);
}

double Kernel::supportRadius() const {
  switch (kind_) {
    case AveragingKernel::centreInVolume: return 0.0;
    case AveragingKernel::gauss: return gaussSupportInWidths * width_;
    case AveragingKernel::lucy: return width_;
  }
  return 0.0;
}

double Kernel::cumulative(double x) const {
  if (kind_ == AveragingKernel::gauss) return 0.5 * std::erfc(-x / (width_ * std::sqrt(2.0)));
  // Lucy (1977) in 1-D, normalised: psi(q) = 5/(4c) (1 + 3q)(1 - q)^3, q = |x|/c < 1;
  // its integral from 0 to q is 5/4 (q - 2q^3 + 2q^4 - 3q^5/5).
  const double q = std::min(std::abs(x) / width_, 1.0);
  const double h = 1.25 * (q - 2.0 * q * q * q + 2.0 * q * q * q * q - 0.6 * q * q * q * q * q);
  return x < 0.0 ? 0.5 - h : 0.5 + h;
}

// Integral of the 1-D kernel centred at x0 over each cell [origin + k size, origin + (k+1) size]
// that the support touches; first = index of w[0].
void Kernel::axisWeights(double x0, double origin, double size, std::size_t n, std::size_t& first,
                         std::vector<double>& w) const {
  w.clear();
  const double support = supportRadius();
  const double lo = std::floor((x0 - support - origin) / size);
  const double hi = std::floor((x0 + support - origin) / size);
  const double kFirst = std::max(lo, 0.0);
  const double kLast = std::min(hi, static_cast<double>(n) - 1.0);
  if (kLast < kFirst) {
    first = 0;
    return;
  }
  first = static_cast<std::size_t>(kFirst);
  const auto last = static_cast<std::size_t>(kLast);
  double below = cumulative(origin + static_cast<double>(first) * size - x0);
  for (std::size_t k = first; k <= last; ++k) {
    const double above = cumulative(origin + static_cast<double>(k + 1) * size - x0);
    w.push_back(above - below);
    below = above;
  }
}

void Kernel::weights(const CylindricalGrid& grid, double r, double z, std::vector<CellWeight>& out) const {
  out.clear();
  if (kind_ == AveragingKernel::centreInVolume) {
    if (auto cell = grid.locate(r, z)) out.push_back({*cell, 1.0});
    return;
  }
  std::size_t firstR = 0, firstZ = 0;
  axisWeights(r, grid.rMin(), grid.radialSize(), grid.radialCount(), firstR, wr_);
  axisWeights(z, grid.zMin(), grid.verticalSize(), grid.verticalCount(), firstZ, wz_);
  // Written in place (no push_back per cell): the points of a snapshot's contacts call
  // this tens of thousands of times per sample.
  out.resize(wr_.size() * wz_.size());
  std::size_t m = 0;
  double total = 0.0;
  for (std::size_t b = 0; b < wz_.size(); ++b) {
    const std::size_t rowStart = grid.index(firstR, firstZ + b);
    for (std::size_t a = 0; a < wr_.size(); ++a) {
      const double w = wr_[a] * wz_[b];
      if (w <= 0.0) continue;
      out[m++] = {rowStart + a, w};
      total += w;
    }
  }
  out.resize(m);
  if (grid.contains(r, z) && total > 0.0)
    for (CellWeight& cw : out) cw.weight /= total;
}

}  // namespace wetgran::dem::cg
