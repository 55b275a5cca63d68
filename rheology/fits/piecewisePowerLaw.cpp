#include "rheology/fits/piecewisePowerLaw.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "rheology/fits/linearLeastSquares.hpp"
#include "rheology/fits/nonlinearLeastSquares.hpp"
#include "rheology/fits/powerLaw.hpp"

namespace wetgran::rheology {
namespace {

Eigen::MatrixXd hingeDesign(const Eigen::VectorXd& u, const std::vector<double>& breaks) {
  Eigen::MatrixXd A(u.size(), 2 + breaks.size());
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    A(i, 0) = 1.0;
    A(i, 1) = u(i);
    for (std::size_t j = 0; j < breaks.size(); ++j) A(i, 2 + j) = std::max(0.0, u(i) - breaks[j]);
  }
  return A;
}

std::string xName(const FitResult& fit) {
  return fit.parameters.back().name;  // the fixed reference is the last parameter
}

}  // namespace

FitResult fitPiecewisePowerLaw(const std::vector<double>& x, const std::vector<double>& eta,
                               const PiecewisePowerLawFitOptions& options) {
  const std::string what = "piecewise power-law fit";
  const std::size_t m = options.breaks;
  if (m < 1 || m > 3) throw std::invalid_argument(what + ": breaks must be 1, 2 or 3");
  const bool inI = options.variable == "I";
  if (!inI && options.variable != "gammadot") {
    throw std::invalid_argument(what + ": variable must be 'gammadot' or 'I'");
  }
  const std::size_t minSeg = std::max<std::size_t>(options.minPointsPerSegment, 2);
  checkFitInput(what, {&x, &eta}, {options.variable, "eta"}, (m + 1) * minSeg);
  const std::size_t n = x.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  Eigen::VectorXd u(n), y(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    if (!(x[i] > 0.0) || !(eta[i] > 0.0)) {
      throw std::invalid_argument(what + ": point " + std::to_string(i) + " has " + options.variable +
                                  " = " + std::to_string(x[i]) + ", eta = " + std::to_string(eta[i]) +
                                  "; a power law needs both > 0");
    }
    u(k) = std::log(x[i] / options.reference);
    y(k) = std::log(eta[i]);
  }

  // Scan: a break sits between sorted points idx-1 and idx; at most ~80 (m <= 2) or
  // ~30 (m = 3) candidate positions, spread evenly over the sorted points.
  const std::size_t maxCandidates = m == 3 ? 30 : 80;
  std::vector<std::size_t> candidates;
  for (std::size_t idx = minSeg; idx + minSeg <= n; ++idx) {
    if (u(idx) > u(idx - 1)) candidates.push_back(idx);
  }
  if (candidates.size() > maxCandidates) {
    std::vector<std::size_t> thinned;
    for (std::size_t c = 0; c < maxCandidates; ++c) {
      thinned.push_back(candidates[c * (candidates.size() - 1) / (maxCandidates - 1)]);
    }
    candidates = thinned;
  }
  double bestCost = std::numeric_limits<double>::infinity();
  Eigen::VectorXd start(2 + 2 * m);
  std::vector<std::size_t> chosen(m);
  std::function<void(std::size_t, std::size_t)> scan = [&](std::size_t level, std::size_t first) {
    if (level == m) {
      if (n - chosen[m - 1] < minSeg) return;
      std::vector<double> breaks(m);
      for (std::size_t j = 0; j < m; ++j) breaks[j] = 0.5 * (u(chosen[j] - 1) + u(chosen[j]));
      try {
        const LinearSolution s = solveLinearLeastSquares(what, hingeDesign(u, breaks), y);
        const double cost = s.residuals.squaredNorm();
        if (cost < bestCost) {
          bestCost = cost;
          start.head(2 + m) = s.coefficients;
          for (std::size_t j = 0; j < m; ++j) start(2 + m + j) = breaks[j];
        }
      } catch (const std::invalid_argument&) {
      }
      return;
    }
    for (std::size_t c = first; c < candidates.size(); ++c) {
      if (level > 0 && candidates[c] - chosen[level - 1] < minSeg) continue;
      chosen[level] = candidates[c];
      scan(level + 1, c + 1);
    }
  };
  scan(0, 0);
  if (!std::isfinite(bestCost)) {
    throw std::invalid_argument(what + ": too few distinct " + options.variable + " values for " +
                                std::to_string(m) + " break points with " + std::to_string(minSeg) +
                                " points per segment");
  }

  // Polish: theta = (a, s, d_1..d_m, b_1..b_m), r = y - a - s u - sum d_j max(0, u - b_j).
  NonlinearProblem problem;
  problem.points = n;
  problem.residual = [&](const Eigen::VectorXd& t, Eigen::VectorXd& r) {
    for (std::size_t i = 0; i < n; ++i) {
      double model = t(0) + t(1) * u(i);
      for (std::size_t j = 0; j < m; ++j) model += t(2 + j) * std::max(0.0, u(i) - t(2 + m + j));
      r(i) = y(i) - model;
    }
  };
  problem.jacobian = [&](const Eigen::VectorXd& t, Eigen::MatrixXd& J) {
    for (std::size_t i = 0; i < n; ++i) {
      J(i, 0) = -1.0;
      J(i, 1) = -u(i);
      for (std::size_t j = 0; j < m; ++j) {
        const bool above = u(i) > t(2 + m + j);
        J(i, 2 + j) = above ? -(u(i) - t(2 + m + j)) : 0.0;
        J(i, 2 + m + j) = above ? t(2 + j) : 0.0;
      }
    }
  };
  NonlinearSolution s;
  try {
    s = solveNonlinearLeastSquares(what, problem, start);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) + "; the break points are not resolved by "
                                "these data: try fewer breaks");
  }
  // The hinge sum is symmetric in the (d_j, b_j) pairs: sort them by break position.
  std::vector<std::size_t> byBreak(m);
  std::iota(byBreak.begin(), byBreak.end(), 0);
  std::sort(byBreak.begin(), byBreak.end(),
            [&](std::size_t a, std::size_t b) { return s.parameters(2 + m + a) < s.parameters(2 + m + b); });

  // Outputs: K_1..K_{m+1}, alpha_1..alpha_{m+1}, break_1..break_m, with G = d out / d theta.
  const std::size_t outs = 3 * m + 2, k = 2 + 2 * m;
  Eigen::VectorXd out(outs);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(outs, k);
  double lnK = s.parameters(0), slope = s.parameters(1);
  Eigen::RowVectorXd dLnK = Eigen::RowVectorXd::Zero(k), dSlope = Eigen::RowVectorXd::Zero(k);
  dLnK(0) = 1.0;
  dSlope(1) = 1.0;
  for (std::size_t seg = 0; seg <= m; ++seg) {
    out(seg) = std::exp(lnK);
    G.row(seg) = out(seg) * dLnK;
    out(m + 1 + seg) = -slope;
    G.row(m + 1 + seg) = -dSlope;
    if (seg == m) break;
    const std::size_t j = byBreak[seg];
    const double d = s.parameters(2 + j), b = s.parameters(2 + m + j);
    // Beyond break b the line gains d (u - b): slope += d, intercept -= d b.
    lnK -= d * b;
    dLnK(2 + j) -= b;
    dLnK(2 + m + j) -= d;
    slope += d;
    dSlope(2 + j) += 1.0;
    out(2 * m + 2 + seg) = options.reference * std::exp(b);
    G(2 * m + 2 + seg, 2 + m + j) = out(2 * m + 2 + seg);
  }
  const Eigen::MatrixXd cov = G * s.covariance * G.transpose();

  FitResult r;
  r.law = "piecewisePowerLaw";
  r.formula = "eta = K_k (x/xRef)^-alpha_k between fitted breaks, continuous (paper section 2)";
  r.residual = "ln(eta)";
  const std::string xUnit = inI ? "" : "1/s";
  for (std::size_t seg = 0; seg <= m; ++seg) {
    r.parameters.push_back({"K" + std::to_string(seg + 1), "Pa s", out(seg), std::sqrt(cov(seg, seg)), false});
  }
  for (std::size_t seg = 0; seg <= m; ++seg) {
    const std::size_t q = m + 1 + seg;
    r.parameters.push_back({"alpha" + std::to_string(seg + 1), "", out(q), std::sqrt(cov(q, q)), false});
  }
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t q = 2 * m + 2 + j;
    r.parameters.push_back({"break" + std::to_string(j + 1), xUnit, out(q), std::sqrt(cov(q, q)), false});
  }
  r.parameters.push_back({inI ? "IRef" : "gammaDotRef", xUnit, options.reference, 0.0, true});
  r.covariance = Eigen::MatrixXd::Zero(outs + 1, outs + 1);
  r.covariance.topLeftCorner(outs, outs) = cov;
  r.rSquared = coefficientOfDetermination(what, y, s.residuals);
  r.residualStandardDeviation = std::sqrt(s.residualVariance);
  r.pointCount = n;
  // Residuals back in the caller's point order.
  r.residuals.assign(n, 0.0);
  for (std::size_t k2 = 0; k2 < n; ++k2) r.residuals[order[k2]] = s.residuals(k2);
  r.ranges = {rangeOf(options.variable, xUnit, x), rangeOf("eta", "Pa s", eta)};
  return r;
}

double piecewisePowerLaw(const FitResult& fit, double x) {
  std::size_t m = 0;
  while (true) {
    const std::string name = "break" + std::to_string(m + 1);
    bool found = false;
    for (const auto& p : fit.parameters) found = found || p.name == name;
    if (!found) break;
    ++m;
  }
  const double xRef = fit.value(xName(fit));
  std::size_t seg = 0;
  while (seg < m && x > fit.value("break" + std::to_string(seg + 1))) ++seg;
  const std::string k = std::to_string(seg + 1);
  return fit.value("K" + k) * std::pow(x / xRef, -fit.value("alpha" + k));
}

// ---- flow-rule row (rheology/fits/flowRules.hpp) ----------------------------------

namespace {
double piecewiseViscosity(const FitResult& f, double x) { return piecewisePowerLaw(f, x); }

// No foam_solver model reads it (JSON and report only), so no range check; but each
// segment with alpha_k > 1 has a shear stress falling with the rate (the paper's dry
// sand: 1.1, 1.7, 1.2), said with the x range of that segment.
void piecewiseWarnings(const FitResult& f, std::vector<std::string>& w) {
  const std::string x = xName(f) == "IRef" ? "I" : "gammadot";
  const std::string unit = x == "I" ? "" : " 1/s";
  for (std::size_t seg = 1; hasParameter(f, ("alpha" + std::to_string(seg)).c_str()); ++seg) {
    const std::string below = "break" + std::to_string(seg - 1), above = "break" + std::to_string(seg);
    const bool hasBelow = seg > 1, hasAbove = hasParameter(f, above.c_str());
    const std::string where = !hasBelow && !hasAbove ? ""
                              : !hasBelow            ? x + " < " + compactNumber(f.value(above)) + unit
                              : !hasAbove            ? x + " > " + compactNumber(f.value(below)) + unit
                                                     : compactNumber(f.value(below)) + " < " + x + " < " +
                                                           compactNumber(f.value(above)) + unit;
    stressFallsWithRateWarning(f, "alpha" + std::to_string(seg), where, w);
  }
}
}  // namespace

const FlowRule piecewisePowerLawFlowRule{"piecewisePowerLaw",
                                         "eta = K_k x^-alpha_k between fitted break points (paper section 2)",
                                         &piecewiseViscosity, nullptr, nullptr, &piecewiseWarnings};

}  // namespace wetgran::rheology
