#pragma once
// The calibration of DEM parameters against a rheometer's flow curves (issue 16;
// docs/calibration.md). Given a campaign's design table (designTable.hpp: the power law
// eta_g = K gammadot_g^-alpha, paper Eq. 2, that the Couette viscometer gave for every
// design point and p_e level) and the measured curves (rheometer CSV):
//
// 1. The surrogate: per p_e level one response surface of ln K and one of alpha over the
//    coded factors x (responseSurface.hpp). ln K, not K: the viscosity's scatter is
//    multiplicative, and the objective is in ln eta.
// 2. The objective: least squares in ln eta_g over the measured points inside the
//    gammadot window, S(x) = sum_i [ln eta_i - ln K_p(x) + alpha_p(x) ln gammadot_i]^2,
//    each point against the surface of its own p_e level.
// 3. The search: S on a grid over the design's box [-1, 1]^k (the surrogate is not to be
//    trusted outside it), then Levenberg-Marquardt from the best grid point with the
//    factors that reach the box's edge held there (a bounded minimum).
// 4. The uncertainty of x*, the delta method about the minimum (Gauss-Newton,
//    J_ij = dr_i/dx_j): from the measurement's scatter, s^2 (J^T J)^-1 with
//    s^2 = S/(n - k); from the surrogate's, A G C_m G^T A^T with A = (J^T J)^-1 J^T,
//    G = dr/dm and C_m the covariance of the surfaces' predictions m = (ln K_p, alpha_p)
//    of one DEM run at x* (the surface's own variance plus the design runs' scatter about
//    it: a run at the calibrated point scatters as theirs did). Their sum over the free factors gives the standard errors (a factor held on
//    the box's edge has none: it is bounded, not determined); over all factors, its
//    eigen-directions: a direction whose standard deviation exceeds the box's
//    half-width is a combination of parameters the data cannot separate
//    (docs/calibration.md, "What the data cannot separate").
// 5. The limits: per p_e level, whether the measured K and alpha lie inside the range the
//    design's points reach; alpha > 1 (stress falling with rate) no frictional rule gives.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "rheology/calibration/designTable.hpp"
#include "rheology/calibration/responseSurface.hpp"
#include "rheology/readers/rheometerCsv.hpp"

namespace wetgran::rheology {

struct CalibrationOptions {
  SurfaceTerms terms = SurfaceTerms::linearCurvature;
  double gammadotMin = 0.0, gammadotMax = 1e300;  // the measured window [1/s]
  double pressureTolerance = 0.05;  // a measured level matches a design level within this
  std::size_t gridPointsMax = 200000;  // the search grid's size (points per factor from it)
};

// One p_e level: its surfaces and what the measurement says there.
struct CalibrationLevel {
  double pe = 0.0;
  ResponseSurface lnK, alpha;
  std::vector<double> gammadot, eta;  // the measured points used (inside the window)
  double measuredK = 0.0, measuredAlpha = 0.0;  // the measurement's own power law (ln eta fit)
  double designKMin = 0.0, designKMax = 0.0, designAlphaMin = 0.0, designAlphaMax = 0.0;
};

// A point of the factor space with what the surrogate predicts there.
struct CalibrationPoint {
  Eigen::VectorXd x;          // coded
  Eigen::VectorXd physical;   // in the factors' units
  double objective = 0.0;     // S(x)
  double rmsLogEta = 0.0;     // sqrt(S/n)
  std::vector<double> K, KError, alpha, alphaError;  // per level: the surfaces at x, +- one run's prediction error
};

struct UncertainDirection {
  Eigen::VectorXd coded;   // unit vector in coded units
  double standardDeviation = 0.0;  // coded units along it (half the box = 1)
  bool separated = true;   // standardDeviation <= 1: the data pin it down within the box
};

struct CalibrationResult {
  std::vector<DesignFactor> factors;
  std::vector<CalibrationLevel> levels;
  std::size_t measuredPoints = 0;
  CalibrationPoint best;                 // the surrogate's minimum
  std::vector<bool> atEdge;              // per factor: x* on the box's edge
  CalibrationPoint closestDesignPoint;   // the design's own point with the smallest S (its measured K, alpha)
  std::string closestDesignName;
  Eigen::MatrixXd covarianceCoded, covariancePhysical;  // of x* (data + surrogate), free factors; NaN for held ones
  Eigen::MatrixXd covarianceData, covarianceSurrogate;  // the two parts, coded
  Eigen::MatrixXd covarianceLocal;                      // over all factors about x*: the directions' source
  std::vector<UncertainDirection> directions;  // eigen-directions of covarianceLocal, largest first
  std::vector<std::string> limits;       // what no point of the design reaches, in words
  std::size_t gridPointsPerFactor = 0, iterations = 0;
};

CalibrationResult calibrate(const DesignTable& design, const RheometerData& measured,
                            const CalibrationOptions& options = {});

// S(x) and the surfaces at x (used for the confirmation run's measured K, alpha too:
// `K`, `alpha` given per level instead of the surfaces').
CalibrationPoint evaluateCalibration(const CalibrationResult& result, const Eigen::VectorXd& x);
double flowCurveObjective(const CalibrationResult& result, const std::vector<double>& K,
                          const std::vector<double>& alpha);

}  // namespace wetgran::rheology
