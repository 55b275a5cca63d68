#include "dem/config/configRules.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dem/config/configKeys.hpp"
#include "dem/geometry/particleRadius.hpp"
#include "dem/interaction/contactDuration.hpp"
#include "dem/interaction/ruptureDistance.hpp"

// The rules sit above the closed forms they check against (t_c, s_crit, the radius
// bounds, the grid height): parameters.hpp, which the engine includes, stays the
// bottom layer; nothing below dem/app includes this file but the reader.

namespace wetgran::dem::config {

namespace {

// A derived number in a message, to 6 digits (the keys' own values are shown exactly).
std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

// Collects the violations; messages in the reader's form (file:line: what).
class Rules {
 public:
  Rules(const RunConfig& c, const KeyOrigins& origins, const std::string& file)
      : c(c), origins_(origins), file_(file) {}

  const RunConfig& c;
  std::vector<RuleViolation> violations;

  bool given(const char* path) const { return origins_.count(path) > 0; }

  // "cell.split_radius_mm = 120 (quick.toml:12)" or "... = 85 (default)".
  std::string shown(const char* path) const {
    const KeySpec& key = *findKey(path);
    const std::string value = path + std::string(" = ") + formatValue(key, key.get(c));
    const auto it = origins_.find(path);
    if (it == origins_.end()) return value + " (default)";
    return value + " (" + it->second.file + ":" + std::to_string(it->second.line) + ")";
  }

  std::string pair(const char* a, const char* relation, const char* b) const {
    return shown(a) + " must be " + relation + " " + shown(b);
  }

  // Records `what` against `mainKey` (the key the message points to) unless `ok`.
  bool require(bool ok, const char* mainKey, const std::string& what) {
    if (ok) return true;
    const auto it = origins_.find(mainKey);
    const KeyOrigin origin = it == origins_.end() ? KeyOrigin{file_, 1} : it->second;
    violations.push_back(RuleViolation{origin, mainKey, origin.where() + what});
    return false;
  }

 private:
  const KeyOrigins& origins_;
  std::string file_;
};

double millimetres(double metres) { return metres * 1e3; }

// A run's step counter is an int64 and its time step * step a double: the whole protocol
// (a bound on the fill, the settling and the shear) must take at most maxStepCount steps,
// which also keeps every printed step count and ETA finite.
constexpr double maxStepCount = 1e15;

void stepCountRule(Rules& r, double timeStep) {
  const RunConfig& c = r.c;
  // The fill lasts a free fall from its top, at most the grid height (1.25 fill heights).
  const double fill = std::sqrt(2.0 * averagingGridHeightFactor * c.cell.fillHeight / 9.81);
  const double steps = (fill + c.protocol.maxSettleTime + c.protocol.shearDuration) / timeStep;
  r.require(steps <= maxStepCount, "protocol.time_step_s",
            r.shown("protocol.time_step_s") + " is too small: the fill, " +
                r.shown("protocol.max_settle_time_s") + " and " + r.shown("protocol.shear_duration_s") +
                " would take " + number(steps) + " steps, more than the " + number(maxStepCount) +
                " a run can count. Use 0 for the default t_c/50");
}

// The time step the engine will use (protocol.time_step_s, or t_c/50 for 0), or 0 if
// the contact law cannot give one (then a violation says why).
double timeStepRule(Rules& r) {
  const RunConfig& c = r.c;
  // The lightest free particle, as dem/geometry builds it (Eq. 8 with m_r = m/2).
  const double radius = smallestRadius(c.material);
  const double mass = c.material.density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  const ContactParameters& contact = c.material.contact;
  double tc = 0.0;
  try {
    tc = contactDuration(contact.normal.stiffness, contact.normal.damping, 0.5 * mass);
  } catch (const std::invalid_argument& error) {
    r.require(false, "material.contact.normal_damping",
              r.shown("material.contact.normal_damping") + " and " +
                  r.shown("material.contact.normal_stiffness") + ": " + error.what());
    return 0.0;
  }
  const double requested = c.protocol.timeStep;
  if (requested == 0.0) return tc / 50.0;
  stepCountRule(r, requested);
  r.require(requested <= tc / 10.0, "protocol.time_step_s",
            r.shown("protocol.time_step_s") + " must be at most t_c/10 = " + number(tc / 10.0) +
                " s, where t_c = " + number(tc) + " s is the contact duration of two of the "
                "lightest free particles (" + r.shown("material.contact.normal_stiffness") + ", " +
                r.shown("material.contact.normal_damping") + ", m = " + number(mass) +
                " kg); a larger step cannot resolve a collision. Use 0 for the default t_c/50 = " +
                number(tc / 50.0) + " s");
  return requested;
}

// 0 < r_i < r_s < r_o (paper Fig. 6); true when they are in order.
bool radiiRules(Rules& r) {
  const CellGeometry& cell = r.c.cell;
  const bool inner = r.require(cell.innerRadius < cell.splitRadius, "cell.split_radius_mm",
                               r.pair("cell.inner_radius_mm", "less than", "cell.split_radius_mm"));
  const bool outer = r.require(cell.splitRadius < cell.outerRadius, "cell.split_radius_mm",
                               r.pair("cell.split_radius_mm", "less than", "cell.outer_radius_mm"));
  return inner && outer;
}

void cellRules(Rules& r, bool ordered) {
  const RunConfig& c = r.c;
  const CellGeometry& cell = c.cell;
  const double d = c.material.diameter;
  r.require(cell.fillHeight > 2.0 * d, "cell.fill_height_mm",
            r.shown("cell.fill_height_mm") + " must exceed two particle diameters (" +
                r.shown("material.diameter_mm") + ")");
  const double degrees = cell.sectorAngle.degrees();
  const bool sectorOk =
      r.require(degrees == 360.0 || degrees <= 180.0, "cell.sector_angle_deg",
                r.shown("cell.sector_angle_deg") +
                    " must be at most 180 for a periodic sector, or 360 for the full ring");
  if (!ordered) return;
  // One wall particle and 1.05 of the largest free particle at each wall
  // (dem/geometry/splitBottomCell.cpp, addFillParticles).
  const double rMax = largestRadius(c.material);
  const double gapWall = 0.5 * d + rMax + 0.05 * rMax;
  r.require(cell.outerRadius - gapWall > cell.innerRadius + gapWall, "cell.outer_radius_mm",
            "the gap between " + r.shown("cell.inner_radius_mm") + " and " +
                r.shown("cell.outer_radius_mm") + " is too narrow for the particles (" +
                r.shown("material.diameter_mm") + "): it must exceed " +
                number(millimetres(2.0 * gapWall)) + " mm");
  if (!sectorOk || degrees == 360.0) return;
  // A particle must never see two images of the same partner: the sector's chord at
  // the inner wall exceeds twice the interaction range (as the engine checks).
  double reach = 2.0 * rMax + c.protocol.neighbourSkin;
  const CapillaryParameters& cap = c.material.capillary;
  if (cap.law != CapillaryLaw::none) {
    reach += capillaryLawRow(cap.law).reach(cap, smallestRadius(c.material));  // Eq. 12
  }
  const double chord = 2.0 * cell.innerRadius * std::sin(0.5 * cell.sectorAngle.radians());
  r.require(chord > 2.0 * reach, "cell.sector_angle_deg",
            r.shown("cell.sector_angle_deg") + " is too narrow at " + r.shown("cell.inner_radius_mm") +
                ": its chord there, " + number(millimetres(chord)) +
                " mm, must exceed twice the interaction range " + number(millimetres(reach)) +
                " mm (the largest particle's diameter" + (cap.law != CapillaryLaw::none ? std::string(
                    ", the bridges' rupture distance (Eq. 12)") : std::string()) + " and " +
                r.shown("protocol.neighbour_skin_mm") + ")");
}

void materialRules(Rules& r) {
  const RunConfig& c = r.c;
  r.require(!(c.material.distribution == RadiusDistribution::monodisperse &&
              c.material.polydispersity > 0.0),
            "material.polydispersity",
            r.shown("material.polydispersity") + " has no effect with " +
                r.shown("material.radius_distribution") +
                ": choose \"uniform\" or \"log_normal\", or set it to 0");
  // A wet run must state its liquid: the paper varies V_b and theta (section 3.3).
  if (c.material.capillary.law == CapillaryLaw::none) return;
  for (const char* path : {"material.capillary.bridge_volume_nl", "material.capillary.contact_angle_deg"}) {
    const KeySpec& key = *findKey(path);
    const std::string range = key.unit.empty() ? key.allowed() : key.allowed() + " " + key.unit;
    r.require(r.given(path), "material.capillary.law",
              "required key " + std::string(path) + " is missing: it must be given when " +
                  r.shown("material.capillary.law") + "; allowed " + range);
  }
}

void shearRules(Rules& r) {
  const RunConfig& c = r.c;
  r.require(c.averaging.start < c.averaging.end, "averaging.end_s",
            r.pair("averaging.start_s", "less than", "averaging.end_s"));
  if (c.averaging.online) {
    r.require(c.averaging.end <= c.protocol.shearDuration, "averaging.end_s",
              r.pair("averaging.end_s", "at most", "protocol.shear_duration_s") +
                  " when averaging.online = true");
  }
  if (c.output.writeSnapshots) {
    r.require(c.output.snapshotStart <= c.protocol.shearDuration, "output.snapshot_start_s",
              r.pair("output.snapshot_start_s", "at most", "protocol.shear_duration_s") +
                  " (or set output.snapshots = false)");
  }
}

// The (r, z) grid of the time average holds at most maxGridCells cells: each has a
// dozen accumulated fields per sample (dem/coarse_graining/cellSums), and a finer grid
// than that cannot be filled by a run's particles anyway.
constexpr double maxGridCells = 1e6;

// The (r, z) cells of the time average fit the gap and the grid height, and there are
// not too many of them (cells as cg::CylindricalGrid::fromConfig rounds them).
void averagingGridRules(Rules& r) {
  const RunConfig& c = r.c;
  const double gap = c.cell.outerRadius - c.cell.innerRadius;
  r.require(c.averaging.radialCellSize <= gap, "averaging.radial_cell_size_mm",
            r.shown("averaging.radial_cell_size_mm") + " must be at most the gap r_o - r_i = " +
                number(millimetres(gap)) + " mm (" + r.shown("cell.inner_radius_mm") + ", " +
                r.shown("cell.outer_radius_mm") + ")");
  const double height = averagingGridHeightFactor * c.cell.fillHeight;
  r.require(c.averaging.verticalCellSize <= height, "averaging.vertical_cell_size_mm",
            r.shown("averaging.vertical_cell_size_mm") + " must be at most the grid height " +
                number(millimetres(height)) + " mm (" + number(averagingGridHeightFactor) + " x " +
                r.shown("cell.fill_height_mm") + ")");
  if (!(gap > 0.0) || c.averaging.radialCellSize > gap || c.averaging.verticalCellSize > height) return;
  const double cells = std::max(1.0, std::round(gap / c.averaging.radialCellSize)) *
                       std::max(1.0, std::ceil(height / c.averaging.verticalCellSize - 1e-9));
  r.require(cells <= maxGridCells, "averaging.radial_cell_size_mm",
            r.shown("averaging.radial_cell_size_mm") + " and " + r.shown("averaging.vertical_cell_size_mm") +
                " give " + number(cells) + " (r, z) cells over the gap " + number(millimetres(gap)) +
                " mm and the grid height " + number(millimetres(height)) + " mm; at most " +
                number(maxGridCells) + " are allowed: choose larger cells (a particle diameter, " +
                r.shown("material.diameter_mm") + ", is a usual size)");
}

// Outputs fall on whole time steps: an interval under one step cannot be kept.
void intervalRules(Rules& r, double timeStep) {
  if (!(timeStep > 0.0)) return;
  const RunConfig& c = r.c;
  auto atLeastOneStep = [&](bool used, double interval, const char* path) {
    if (!used) return;
    r.require(interval >= timeStep, path,
              r.shown(path) + " must be at least one time step, " + number(timeStep) + " s");
  };
  atLeastOneStep(true, c.output.vtkInterval, "output.vtk_interval_s");
  atLeastOneStep(c.output.writeSnapshots, c.output.snapshotInterval, "output.snapshot_interval_s");
  atLeastOneStep(c.averaging.online, c.averaging.interval, "averaging.interval_s");
}

}  // namespace

std::vector<RuleViolation> ruleViolations(const RunConfig& config, const KeyOrigins& origins,
                                          const std::string& file) {
  Rules rules(config, origins, file);
  const bool ordered = radiiRules(rules);
  shearRules(rules);
  materialRules(rules);
  cellRules(rules, ordered);
  averagingGridRules(rules);
  intervalRules(rules, timeStepRule(rules));
  return std::move(rules.violations);
}

std::vector<RuleViolation> cellRuleViolations(const RunConfig& config, const std::string& file) {
  const KeyOrigins none;  // Rules keeps a reference: it must outlive them
  Rules rules(config, none, file);
  cellRules(rules, radiiRules(rules));
  return std::move(rules.violations);
}

}  // namespace wetgran::dem::config
