#include "rheology/calibration/calibration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "rheology/fits/powerLaw.hpp"

namespace wetgran::rheology {

namespace {

std::string number(double v, int digits = 3) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string kPa(double pe) { return number(pe / 1000.0, 4) + " kPa"; }

// The residuals r_i = ln eta_i - ln K_p(x) + alpha_p(x) ln gammadot_i of every measured
// point, level after level, and their Jacobian dr/dx.
void residuals(const CalibrationResult& c, const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
  r.resize(static_cast<Eigen::Index>(c.measuredPoints));
  if (J) J->resize(r.size(), x.size());
  Eigen::Index i = 0;
  for (const auto& level : c.levels) {
    const double lnK = level.lnK.value(x), alpha = level.alpha.value(x);
    Eigen::VectorXd gK, gA;
    if (J) {
      gK = level.lnK.gradient(x);
      gA = level.alpha.gradient(x);
    }
    for (std::size_t q = 0; q < level.gammadot.size(); ++q, ++i) {
      const double lg = std::log(level.gammadot[q]);
      r(i) = std::log(level.eta[q]) - lnK + alpha * lg;
      if (J) J->row(i) = (-gK + lg * gA).transpose();
    }
  }
}

double objectiveAt(const CalibrationResult& c, const Eigen::VectorXd& x) {
  Eigen::VectorXd r;
  residuals(c, x, r, nullptr);
  return r.squaredNorm();
}

// Levenberg-Marquardt on S(x) inside [-1, 1]^k: a factor on the edge whose descent
// direction leaves the box is held there (the bounded minimum's active set).
Eigen::VectorXd boundedLevenbergMarquardt(const CalibrationResult& c, Eigen::VectorXd x, std::size_t& iterations) {
  double lambda = 1e-3;
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  residuals(c, x, r, &J);
  double S = r.squaredNorm();
  const Eigen::Index k = x.size();
  for (iterations = 0; iterations < 500; ++iterations) {
    const Eigen::VectorXd g = J.transpose() * r;  // half the gradient of S
    std::vector<Eigen::Index> free;
    for (Eigen::Index j = 0; j < k; ++j) {
      const bool heldLow = x(j) <= -1.0 && g(j) > 0.0, heldHigh = x(j) >= 1.0 && g(j) < 0.0;
      if (!heldLow && !heldHigh) free.push_back(j);
    }
    if (free.empty()) break;
    Eigen::MatrixXd Jf(J.rows(), static_cast<Eigen::Index>(free.size()));
    for (std::size_t q = 0; q < free.size(); ++q) Jf.col(static_cast<Eigen::Index>(q)) = J.col(free[q]);
    const Eigen::MatrixXd M = Jf.transpose() * Jf;
    bool accepted = false;
    while (lambda < 1e12) {
      Eigen::MatrixXd A = M;
      A.diagonal() += lambda * M.diagonal() + Eigen::VectorXd::Constant(M.rows(), 1e-12 * (1.0 + M.trace()));
      const Eigen::VectorXd step = A.ldlt().solve(-(Jf.transpose() * r));
      Eigen::VectorXd trial = x;
      for (std::size_t q = 0; q < free.size(); ++q) trial(free[q]) += step(static_cast<Eigen::Index>(q));
      trial = trial.cwiseMax(-1.0).cwiseMin(1.0);
      Eigen::VectorXd rt;
      Eigen::MatrixXd Jt;
      residuals(c, trial, rt, &Jt);
      const double St = rt.squaredNorm();
      if (St <= S) {
        const double change = (trial - x).norm();
        x = trial;
        r = rt;
        J = Jt;
        const double gain = S - St;
        S = St;
        lambda = std::max(lambda / 10.0, 1e-12);
        accepted = true;
        if (change < 1e-10 || gain <= 1e-15 * (1.0 + S)) return x;
        break;
      }
      lambda *= 10.0;
    }
    if (!accepted) break;
  }
  return x;
}

std::vector<std::vector<const DesignRow*>> rowsByLevel(const DesignTable& design, double tolerance,
                                                       std::vector<double>& levels) {
  std::vector<std::vector<const DesignRow*>> groups;
  for (const auto& row : design.rows) {
    std::size_t g = 0;
    for (; g < levels.size(); ++g)
      if (std::abs(row.pe - levels[g]) <= tolerance * levels[g]) break;
    if (g == levels.size()) {
      levels.push_back(row.pe);
      groups.emplace_back();
    }
    groups[g].push_back(&row);
  }
  return groups;
}

}  // namespace

double flowCurveObjective(const CalibrationResult& c, const std::vector<double>& K, const std::vector<double>& alpha) {
  if (K.size() != c.levels.size() || alpha.size() != c.levels.size()) {
    throw std::invalid_argument("flowCurveObjective: one K and one alpha per p_e level needed");
  }
  double S = 0.0;
  for (std::size_t p = 0; p < c.levels.size(); ++p) {
    const auto& level = c.levels[p];
    for (std::size_t q = 0; q < level.gammadot.size(); ++q) {
      const double r = std::log(level.eta[q]) - std::log(K[p]) + alpha[p] * std::log(level.gammadot[q]);
      S += r * r;
    }
  }
  return S;
}

CalibrationPoint evaluateCalibration(const CalibrationResult& c, const Eigen::VectorXd& x) {
  CalibrationPoint p;
  p.x = x;
  p.physical.resize(x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) p.physical(j) = c.factors[static_cast<std::size_t>(j)].physical(x(j));
  for (const auto& level : c.levels) {
    const double lnK = level.lnK.value(x);
    p.K.push_back(std::exp(lnK));
    p.KError.push_back(std::exp(lnK) * std::sqrt(level.lnK.predictionVariance(x)));  // K dlnK
    p.alpha.push_back(level.alpha.value(x));
    p.alphaError.push_back(std::sqrt(level.alpha.predictionVariance(x)));
  }
  p.objective = objectiveAt(c, x);
  p.rmsLogEta = std::sqrt(p.objective / static_cast<double>(c.measuredPoints));
  return p;
}

CalibrationResult calibrate(const DesignTable& design, const RheometerData& measured, const CalibrationOptions& o) {
  CalibrationResult c;
  c.factors = design.factors;
  const std::size_t k = design.factors.size();
  const std::vector<std::string> names = design.factorNames();

  // 1. the surrogate, per p_e level of the design
  std::vector<double> designLevels;
  const auto groups = rowsByLevel(design, o.pressureTolerance, designLevels);
  // the measured levels, each matched to a design level
  const auto measuredLevels = groupByPressure(measured, o.pressureTolerance);
  for (const auto& ml : measuredLevels) {
    std::size_t g = 0;
    for (; g < designLevels.size(); ++g)
      if (std::abs(ml.pe - designLevels[g]) <= o.pressureTolerance * designLevels[g]) break;
    if (g == designLevels.size()) {
      std::string have;
      for (double pe : designLevels) have += (have.empty() ? "" : ", ") + kPa(pe);
      throw std::invalid_argument(measured.file.string() + ": the curve at p_e = " + kPa(ml.pe) +
                                  " has no DEM level in the design table " + design.file.string() + " (it has " +
                                  have + "): run the campaign at the measurement's p_e");
    }
    CalibrationLevel level;
    level.pe = designLevels[g];
    Eigen::MatrixXd x(static_cast<Eigen::Index>(groups[g].size()), static_cast<Eigen::Index>(k));
    Eigen::VectorXd lnK(x.rows()), alpha(x.rows());
    level.designKMin = level.designAlphaMin = std::numeric_limits<double>::infinity();
    level.designKMax = level.designAlphaMax = -std::numeric_limits<double>::infinity();
    for (std::size_t q = 0; q < groups[g].size(); ++q) {
      const DesignRow& row = *groups[g][q];
      x.row(static_cast<Eigen::Index>(q)) = row.x.transpose();
      lnK(static_cast<Eigen::Index>(q)) = std::log(row.K);
      alpha(static_cast<Eigen::Index>(q)) = row.alpha;
      level.designKMin = std::min(level.designKMin, row.K);
      level.designKMax = std::max(level.designKMax, row.K);
      level.designAlphaMin = std::min(level.designAlphaMin, row.alpha);
      level.designAlphaMax = std::max(level.designAlphaMax, row.alpha);
    }
    const std::string where = design.file.string() + ", p_e = " + kPa(level.pe);
    level.lnK = fitResponseSurface("ln K of " + where, x, lnK, o.terms, names);
    level.alpha = fitResponseSurface("alpha of " + where, x, alpha, o.terms, names);
    for (std::size_t row : ml.rows) {
      if (measured.gammadot[row] < o.gammadotMin || measured.gammadot[row] > o.gammadotMax) continue;
      level.gammadot.push_back(measured.gammadot[row]);
      level.eta.push_back(measured.eta[row]);
    }
    if (level.gammadot.size() < 3) {
      throw std::invalid_argument(measured.file.string() + ": at p_e = " + kPa(ml.pe) + " only " +
                                  std::to_string(level.gammadot.size()) +
                                  " points lie inside the gammadot window; at least 3 needed");
    }
    const FitResult own = fitPowerLaw(level.gammadot, level.eta);
    level.measuredK = own.value("K");
    level.measuredAlpha = own.value("alpha");
    c.measuredPoints += level.gammadot.size();
    c.levels.push_back(std::move(level));
  }
  if (c.measuredPoints <= k) {
    throw std::invalid_argument(measured.file.string() + ": " + std::to_string(c.measuredPoints) +
                                " measured points for " + std::to_string(k) + " parameters");
  }

  // 3. the search: a grid over the box, then bounded Levenberg-Marquardt
  std::size_t g = 3;
  while (std::pow(static_cast<double>(g + 2), static_cast<double>(k)) <= static_cast<double>(o.gridPointsMax)) g += 2;
  c.gridPointsPerFactor = g;
  Eigen::VectorXd x(static_cast<Eigen::Index>(k)), bestX;
  double bestS = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> index(k, 0);
  for (bool more = true; more;) {
    for (std::size_t j = 0; j < k; ++j) x(static_cast<Eigen::Index>(j)) = -1.0 + 2.0 * index[j] / (g - 1.0);
    const double S = objectiveAt(c, x);
    if (S < bestS) {
      bestS = S;
      bestX = x;
    }
    more = false;
    for (std::size_t j = 0; j < k; ++j) {
      if (++index[j] < g) {
        more = true;
        break;
      }
      index[j] = 0;
    }
  }
  const Eigen::VectorXd xStar = boundedLevenbergMarquardt(c, bestX, c.iterations);
  c.best = evaluateCalibration(c, xStar);
  for (std::size_t j = 0; j < k; ++j) c.atEdge.push_back(std::abs(xStar(static_cast<Eigen::Index>(j))) >= 1.0 - 1e-9);

  // 4. the uncertainty about x* (delta method, Gauss-Newton)
  Eigen::VectorXd r;
  Eigen::MatrixXd Jall;
  residuals(c, xStar, r, &Jall);
  const double s2 = r.squaredNorm() / static_cast<double>(c.measuredPoints - k);
  // the surfaces' predictions m = (ln K_p, alpha_p) at x*, independent between surfaces
  const Eigen::Index P = static_cast<Eigen::Index>(c.levels.size());
  Eigen::MatrixXd Cm = Eigen::MatrixXd::Zero(2 * P, 2 * P), G = Eigen::MatrixXd::Zero(r.size(), 2 * P);
  Eigen::Index i = 0;
  for (Eigen::Index p = 0; p < P; ++p) {
    const auto& level = c.levels[static_cast<std::size_t>(p)];
    Cm(2 * p, 2 * p) = level.lnK.predictionVariance(xStar);
    Cm(2 * p + 1, 2 * p + 1) = level.alpha.predictionVariance(xStar);
    for (double gd : level.gammadot) {
      G(i, 2 * p) = -1.0;
      G(i, 2 * p + 1) = std::log(gd);
      ++i;
    }
  }
  // Over the factors in `over`: s^2 (J^T J)^-1 and A G C_m G^T A^T (header), as k x k
  // matrices with NaN in the rows and columns of the others.
  auto deltaCovariance = [&](const std::vector<Eigen::Index>& over, Eigen::MatrixXd& data, Eigen::MatrixXd& surrogate) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    data = surrogate = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k), nan);
    if (over.empty()) return;
    Eigen::MatrixXd J(Jall.rows(), static_cast<Eigen::Index>(over.size()));
    for (std::size_t q = 0; q < over.size(); ++q) J.col(static_cast<Eigen::Index>(q)) = Jall.col(over[q]);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(J.transpose() * J);
    const double floor = 1e-12 * std::max(eig.eigenvalues().maxCoeff(), 1e-300);
    Eigen::VectorXd inverse = eig.eigenvalues();
    for (Eigen::Index j = 0; j < inverse.size(); ++j) inverse(j) = 1.0 / std::max(inverse(j), floor);
    const Eigen::MatrixXd Minv = eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
    const Eigen::MatrixXd A = Minv * J.transpose();
    const Eigen::MatrixXd Cs = A * G * Cm * G.transpose() * A.transpose();
    for (std::size_t a = 0; a < over.size(); ++a)
      for (std::size_t b = 0; b < over.size(); ++b) {
        data(over[a], over[b]) = s2 * Minv(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
        surrogate(over[a], over[b]) = Cs(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
      }
  };
  // The standard errors: over the free factors only (a factor held on the box's edge
  // is bounded there, not determined: it has none). The directions: over all factors
  // about x*, the local question which combinations the curves cannot tell apart.
  std::vector<Eigen::Index> free, all;
  for (std::size_t j = 0; j < k; ++j) {
    all.push_back(static_cast<Eigen::Index>(j));
    if (!c.atEdge[j]) free.push_back(static_cast<Eigen::Index>(j));
  }
  deltaCovariance(free, c.covarianceData, c.covarianceSurrogate);
  c.covarianceCoded = c.covarianceData + c.covarianceSurrogate;
  Eigen::MatrixXd localData, localSurrogate;
  deltaCovariance(all, localData, localSurrogate);
  c.covarianceLocal = localData + localSurrogate;
  // physical = D coded about x* (D the factors' slopes there: the half-width, or value x
  // half the log width on a log scale): the delta method once more
  Eigen::VectorXd slope(static_cast<Eigen::Index>(k));
  for (std::size_t j = 0; j < k; ++j)
    slope(static_cast<Eigen::Index>(j)) = design.factors[j].slope(xStar(static_cast<Eigen::Index>(j)));
  c.covariancePhysical = slope.asDiagonal() * c.covarianceCoded * slope.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> directions(c.covarianceLocal);
  for (Eigen::Index j = static_cast<Eigen::Index>(k) - 1; j >= 0; --j) {
    UncertainDirection d;
    d.coded = directions.eigenvectors().col(j);
    // sign: the largest component positive, so the report reads the same on every machine
    Eigen::Index big = 0;
    d.coded.cwiseAbs().maxCoeff(&big);
    if (d.coded(big) < 0.0) d.coded = -d.coded;
    d.standardDeviation = std::sqrt(std::max(directions.eigenvalues()(j), 0.0));
    d.separated = d.standardDeviation <= 1.0;
    c.directions.push_back(d);
  }

  // the design's own closest point (its measured K, alpha at every level)
  std::map<std::string, std::vector<const DesignRow*>> byName;
  for (const auto& row : design.rows) byName[row.name].push_back(&row);
  double closest = std::numeric_limits<double>::infinity();
  for (const auto& [name, rows] : byName) {
    std::vector<double> K(c.levels.size(), 0.0), alpha(c.levels.size(), 0.0);
    std::size_t found = 0;
    for (std::size_t p = 0; p < c.levels.size(); ++p)
      for (const DesignRow* row : rows)
        if (std::abs(row->pe - c.levels[p].pe) <= o.pressureTolerance * c.levels[p].pe) {
          K[p] = row->K;
          alpha[p] = row->alpha;
          ++found;
          break;
        }
    if (found != c.levels.size()) continue;
    const double S = flowCurveObjective(c, K, alpha);
    if (S < closest) {
      closest = S;
      c.closestDesignName = name;
      c.closestDesignPoint = evaluateCalibration(c, rows.front()->x);
      c.closestDesignPoint.K = K;
      c.closestDesignPoint.alpha = alpha;
      c.closestDesignPoint.KError.assign(K.size(), 0.0);
      c.closestDesignPoint.alphaError.assign(K.size(), 0.0);
      c.closestDesignPoint.objective = S;
      c.closestDesignPoint.rmsLogEta = std::sqrt(S / static_cast<double>(c.measuredPoints));
    }
  }

  // 5. the limits, in words
  for (const auto& level : c.levels) {
    const std::string at = "at p_e = " + kPa(level.pe) + ": ";
    if (level.measuredAlpha > level.designAlphaMax || level.measuredAlpha < level.designAlphaMin) {
      c.limits.push_back(at + "the measured alpha = " + number(level.measuredAlpha) +
                         " lies outside what the design's points give (" + number(level.designAlphaMin) + " to " +
                         number(level.designAlphaMax) + "): no point of the design matches the curve's slope" +
                         (level.measuredAlpha > 1.0
                              ? "; alpha > 1 is a shear stress falling with the rate (paper Eq. 2 with Eq. 1), "
                                "which no frictional rule mu(I) + c gives"
                              : ""));
    }
    if (level.measuredK > level.designKMax || level.measuredK < level.designKMin) {
      c.limits.push_back(at + "the measured K = " + number(level.measuredK, 4) + " Pa s lies outside the design's " +
                         number(level.designKMin, 4) + " to " + number(level.designKMax, 4) +
                         " Pa s: the design's box does not reach the curve's level");
    }
  }
  for (std::size_t j = 0; j < k; ++j) {
    if (!c.atEdge[j]) continue;
    const bool high = xStar(static_cast<Eigen::Index>(j)) > 0.0;
    c.limits.push_back("the best point lies on the box's " + std::string(high ? "upper" : "lower") + " edge in " +
                       design.factors[j].name + " (" + number(design.factors[j].physical(high ? 1.0 : -1.0)) +
                       "): the minimum may lie beyond the design; widen factors." + design.factors[j].name +
                       " and run the campaign again (the surrogate is not extrapolated)");
  }
  return c;
}

}  // namespace wetgran::rheology
