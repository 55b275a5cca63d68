#include "rheology/fits/muTable.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rheology/fits/flowRules.hpp"

namespace wetgran::rheology {

MuTable binMuTable(const FlowPoints& pts, const MuTableOptions& o) {
  const std::string what = "mu(I, p) table";
  if (o.iBins < 2 || o.pBins < 1) throw std::invalid_argument(what + ": need --I-bins >= 2 and --p-bins >= 1");
  if (pts.size() == 0) throw std::invalid_argument(what + ": no points");
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!(pts.I[i] > 0.0) || !(pts.p[i] > 0.0) || !std::isfinite(pts.tau[i])) {
      throw std::invalid_argument(what + ": point " + std::to_string(i) + " has I = " +
                                  std::to_string(pts.I[i]) + ", p = " + std::to_string(pts.p[i]) +
                                  "; the table needs I > 0, p > 0 and finite |tau|");
    }
  }
  const auto [iLo, iHi] = std::minmax_element(pts.I.begin(), pts.I.end());
  const auto [pLo, pHi] = std::minmax_element(pts.p.begin(), pts.p.end());
  const double i0 = o.iMin.value_or(*iLo), i1 = o.iMax.value_or(*iHi);
  const double p0 = o.pMin.value_or(*pLo), p1 = o.pMax.value_or(*pHi);
  if (!(i0 > 0.0 && i1 > i0)) throw std::invalid_argument(what + ": the I range must satisfy 0 < I-min < I-max");
  if (!(p1 > p0)) throw std::invalid_argument(what + ": the p range must satisfy p-min < p-max");

  MuTable t;
  const std::size_t nI = o.iBins, nP = o.pBins;
  for (std::size_t k = 0; k <= nI; ++k) t.iEdges.push_back(i0 * std::pow(i1 / i0, double(k) / nI));
  for (std::size_t k = 0; k <= nP; ++k) t.pEdges.push_back(p0 + (p1 - p0) * double(k) / nP);
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(nP, nI);
  Eigen::MatrixXi count = Eigen::MatrixXi::Zero(nP, nI);
  const auto bin = [](const std::vector<double>& edges, double v, bool logScale) -> long {
    if (v < edges.front() || v > edges.back()) return -1;
    const double f = logScale ? std::log(v / edges.front()) / std::log(edges.back() / edges.front())
                              : (v - edges.front()) / (edges.back() - edges.front());
    return std::min<long>(static_cast<long>(f * (edges.size() - 1)), static_cast<long>(edges.size()) - 2);
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const long a = bin(t.pEdges, pts.p[i], false), b = bin(t.iEdges, pts.I[i], true);
    if (a < 0 || b < 0) continue;  // outside a user-chosen window
    sum(a, b) += pts.tau[i] / pts.p[i];
    ++count(a, b);
  }

  std::vector<Eigen::VectorXd> rows;
  std::vector<Eigen::VectorXi> rowCounts;
  std::vector<std::vector<bool>> rowFilled;
  for (std::size_t a = 0; a < nP; ++a) {
    std::vector<std::size_t> good;
    for (std::size_t b = 0; b < nI; ++b) {
      if (count(a, b) >= static_cast<int>(std::max<std::size_t>(o.minCount, 1))) good.push_back(b);
    }
    if (good.empty()) {
      ++t.droppedRows;
      continue;
    }
    Eigen::VectorXd row(nI);
    std::vector<bool> filled(nI, true);
    for (std::size_t b : good) {
      row(b) = sum(a, b) / count(a, b);
      filled[b] = false;
    }
    for (std::size_t b = 0; b < nI; ++b) {
      if (!filled[b]) continue;
      const auto hi = std::lower_bound(good.begin(), good.end(), b);
      if (hi == good.begin()) row(b) = row(good.front());
      else if (hi == good.end()) row(b) = row(good.back());
      else {
        const std::size_t l = *(hi - 1), h = *hi;
        const double w = double(b - l) / double(h - l);  // equal spacing in ln I
        row(b) = (1.0 - w) * row(l) + w * row(h);
      }
    }
    rows.push_back(row);
    rowCounts.push_back(count.row(a).transpose());
    rowFilled.push_back(filled);
    t.p.push_back(0.5 * (t.pEdges[a] + t.pEdges[a + 1]));
  }
  if (rows.empty()) {
    throw std::invalid_argument(what + ": no bin holds " + std::to_string(o.minCount) +
                                " cells or more; use fewer bins or a smaller --min-bin-count");
  }
  for (std::size_t b = 0; b < nI; ++b) t.I.push_back(std::sqrt(t.iEdges[b] * t.iEdges[b + 1]));
  t.mu.resize(rows.size(), nI);
  t.count.resize(rows.size(), nI);
  t.filled.resize(rows.size(), nI);
  for (std::size_t a = 0; a < rows.size(); ++a) {
    t.mu.row(a) = rows[a].transpose();
    t.count.row(a) = rowCounts[a].transpose();
    for (std::size_t b = 0; b < nI; ++b) t.filled(a, b) = rowFilled[a][b];
  }
  return t;
}

std::vector<std::string> muTableWarnings(const MuTable& t) {
  std::size_t falling = 0, steps = 0;
  double worstAlpha = -std::numeric_limits<double>::infinity();
  Eigen::Index worstRow = 0, worstColumn = 0;
  for (Eigen::Index a = 0; a < t.mu.rows(); ++a) {
    for (Eigen::Index b = 0; b + 1 < t.mu.cols(); ++b, ++steps) {
      const double mu0 = t.mu(a, b), mu1 = t.mu(a, b + 1);
      if (!(mu1 < mu0)) continue;
      ++falling;
      // mu falling to 0 is the steepest of all
      const double alpha = mu1 > 0.0 ? 1.0 - std::log(mu1 / mu0) / std::log(t.I[b + 1] / t.I[b])
                                     : std::numeric_limits<double>::infinity();
      if (alpha > worstAlpha) {
        worstAlpha = alpha;
        worstRow = a;
        worstColumn = b;
      }
    }
  }
  if (falling == 0) return {};
  const Eigen::Index a = worstRow, b = worstColumn;
  return {"muTable: mu = |tau|/p falls with I in " + std::to_string(falling) + " of " + std::to_string(steps) +
          " steps between neighbouring I bins (steepest at p = " + compactNumber(t.p[a]) + " Pa, from mu = " +
          compactNumber(t.mu(a, b)) + " at I = " + compactNumber(t.I[b]) + " to " + compactNumber(t.mu(a, b + 1)) +
          " at I = " + compactNumber(t.I[b + 1]) + ": local alpha = 1 - dln(mu)/dln(I) = " + compactNumber(worstAlpha) +
          "). There the shear stress falls as the strain rate rises, as for a power law with alpha > 1 (paper Eq. 2): "
          "ill-posed as a continuum model, a shear band narrows to one cell in OpenFOAM. Where it is noise, fewer "
          "--I-bins or a larger --min-bin-count smooth it"};
}

}  // namespace wetgran::rheology
