#pragma once
// The tabulated flow rule mu(I, p) = |tau|/p, read by the foam_solver tabulated model
// (docs/file-formats.md, "muTable"): the selected cells are binned on a grid
// logarithmic in I and linear in p, and each bin holds the mean of |tau|/p of its
// cells. Bins with fewer than `minCount` cells are filled along their p row, by
// linear interpolation in ln I between the nearest filled bins and by the nearest
// filled bin beyond the ends; p rows without any filled bin are left out. The JSON
// copy says which bins were filled and how many cells each holds.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "rheology/fits/pointSelection.hpp"

namespace wetgran::rheology {

struct MuTableOptions {
  std::size_t iBins = 12;
  std::size_t pBins = 6;
  std::optional<double> iMin, iMax;  // default: range of the data
  std::optional<double> pMin, pMax;  // [Pa]
  std::size_t minCount = 3;          // cells a bin needs to stand on its own
};

struct MuTable {
  std::vector<double> I;  // bin centres (geometric), increasing
  std::vector<double> p;  // bin centres [Pa], increasing
  Eigen::MatrixXd mu;     // p rows x I columns
  Eigen::MatrixXi count;  // cells per bin
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> filled;  // true: value filled from neighbours
  std::vector<double> iEdges, pEdges;
  std::size_t droppedRows = 0;
};

// Throws std::invalid_argument if the options are inconsistent or no bin has enough cells.
MuTable binMuTable(const FlowPoints& points, const MuTableOptions& options = {});

// At fixed p, tau = mu p falls with the strain rate where mu falls with I: the table's
// local power-law index alpha = 1 - d ln mu / d ln I is > 1 there, and the rule is
// ill-posed as a continuum model (as a power law with alpha > 1, paper Eq. 2; see
// stressFallsWithRateWarning). One warning (empty: none) with the number of such steps
// between neighbouring I bins and the steepest; granularTable checks the same.
std::vector<std::string> muTableWarnings(const MuTable& table);

}  // namespace wetgran::rheology
