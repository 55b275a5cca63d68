#pragma once
// Kernel functions of the micro-macro transition: how much of a particle (or of a
// point on a contact's branch vector) each averaging volume receives.
//
// - centreInVolume: the paper's "i in Delta V" sums (Eq. 13-15): all of it goes to the
//   cell that holds the point.
// - gauss, lucy: smooth coarse-graining functions (Weinhart, Thornton, Luding, Bokhove
//   2012), as products psi(r - r_i) psi(z - z_i) in the (r, z) half-plane; the phi
//   average turns a 3-D kernel of width w << r into this 2-D one divided by Theta r.
//   The Gaussian product is the isotropic 2-D Gaussian; the Lucy product is not exactly
//   isotropic but has compact support and a closed-form integral.
//
// Each cell receives the kernel's integral over the cell (not its value at the centre),
// so the weights stay exact however the width compares with the cell size, and the
// Gaussian tends to centreInVolume as its width goes to zero. For a point inside the
// grid the weights are normalised to sum to one: the part of the kernel beyond a wall
// is given back to the cells inside, so mass, momentum and stress are conserved
// exactly (field integrals equal the particle sums to round-off).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dem/coarse_graining/cylindricalGrid.hpp"
#include "dem/config/parameters.hpp"

namespace wetgran::dem::cg {

struct CellWeight {
  std::size_t cell;
  double weight;
};

class Kernel {
 public:
  // width: Gauss standard deviation, or Lucy cut-off radius [m]; unused for centreInVolume.
  Kernel(AveragingKernel kind, double width);
  static Kernel fromConfig(const RunConfig& config);

  AveragingKernel kind() const { return kind_; }
  double width() const { return width_; }
  // Distance beyond which a point gives nothing to a cell (0 for centreInVolume).
  double supportRadius() const;

  // Replaces `out` with the weights of the point (r, z) on the cells of `grid`.
  // Points inside the grid: weights sum to one. Points outside: centreInVolume gives
  // nothing, smooth kernels the part of their integral that falls inside.
  void weights(const CylindricalGrid& grid, double r, double z, std::vector<CellWeight>& out) const;

 private:
  // Integral of the 1-D kernel centred at 0 from -infinity to x.
  double cumulative(double x) const;
  void axisWeights(double x0, double origin, double size, std::size_t n,
                   std::size_t& first, std::vector<double>& w) const;

  AveragingKernel kind_;
  double width_;
  mutable std::vector<double> wr_, wz_;  // scratch, reused between calls
};

const char* kernelName(AveragingKernel kind);
// The kernel of a name kernelName gives; std::nullopt for any other text.
std::optional<AveragingKernel> kernelFromName(const std::string& name);

}  // namespace wetgran::dem::cg
