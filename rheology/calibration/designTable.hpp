#pragma once
// The design table of a calibration campaign (docs/file-formats.md, "Calibration design
// table"; written by workflow/calibration/designTable.py): per DEM design point and p_e
// level, the point's coded factors x in [-1, 1] and the power law eta_g = K gammadot_g^-alpha
// that the Couette viscometer gave with the point's carried rule. Comment lines
// `# factor.NAME = LOW, HIGH` before the header give each factor's physical box (coded
// -1 = LOW, +1 = HIGH, linear in between), `# factor.NAME = LOW, HIGH, log` that of a factor
// coded on a log scale (x linear in ln value; workflow/calibration/design.py); the header is
//   name,p_e[Pa],x_NAME...,K[Pa s],K_se[Pa s],alpha,alpha_se
// with one x_ column per factor, in the order of the comments.
#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace wetgran::rheology {

struct DesignFactor {
  std::string name;  // mu_c, mu_r, vb_nl, theta_deg (workflow/calibration/design.py)
  double low = 0.0, high = 0.0;
  bool logScale = false;  // coded linearly in ln value (low > 0)
  // coded -> physical: the box's centre plus coded times its half-width, in the value or in ln value
  double physical(double coded) const {
    if (logScale) return std::exp(0.5 * (std::log(low) + std::log(high)) + 0.5 * coded * std::log(high / low));
    return 0.5 * (low + high) + 0.5 * coded * (high - low);
  }
  // d physical / d coded at `coded`: what carries a coded standard error into physical units
  double slope(double coded) const { return logScale ? 0.5 * std::log(high / low) * physical(coded) : 0.5 * (high - low); }
};

struct DesignRow {
  std::string name;
  double pe = 0.0;          // [Pa]
  Eigen::VectorXd x;        // coded
  double K = 0.0, KError = 0.0, alpha = 0.0, alphaError = 0.0;
  std::size_t line = 0;
};

struct DesignTable {
  std::filesystem::path file;
  std::vector<DesignFactor> factors;
  std::vector<DesignRow> rows;
  std::vector<std::string> factorNames() const;
};

// Reads and checks a design table: every factor has a box (LOW < HIGH), every row finite
// values, |x| <= 1 (a point outside the box cannot be in the design), K > 0, standard
// errors >= 0. Throws std::runtime_error naming the file, line and column.
DesignTable readDesignTable(const std::filesystem::path& file);

}  // namespace wetgran::rheology
