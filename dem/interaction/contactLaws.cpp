// The contact-law table (contactLaws.hpp): one row per law, in the order the
// configuration writer prints their keys.
#include "dem/interaction/contactLaws.hpp"

#include <stdexcept>

#include "dem/interaction/pairForceKernel.hpp"
#include "dem/interaction/willettFull.hpp"
#include "dem/interaction/willettSimple.hpp"

namespace wetgran::dem {

namespace {

constexpr bool open = true;
constexpr bool closed = false;
constexpr double huge = 1e12;
constexpr double nl = 1e-12;  // 1 nl = 1e-12 m^3

using C = ContactParameters;
using B = CapillaryParameters;

double touching(const CapillaryParameters&, double) { return 0.0; }

// Eq. 12: a bridge reaches s_crit of the smallest particle beyond touching.
double bridgeReach(const CapillaryParameters& p, double smallestRadius) {
  return liquidBridgeReach(p, smallestRadius);
}

// Eq. 11 (scalar callers: R / V_b, see willettSimple.hpp).
double willettSimpleBridge(const PairLaw& law, double gap, double radius) {
  return willettSimpleForce(gap, radius, law.surfaceTension, law.cosTheta, radius / law.bridgeVolume);
}

// Willett et al. 2000, appendix: one set of coefficients for a monodisperse packing.
double willettFullBridge(const PairLaw& law, double gap, double radius) {
  return law.fullPerPair
             ? willettFull(gap, radius, law.surfaceTension, law.bridgeVolume, law.contactAngleRad)
             : willettFull(gap, radius, law.surfaceTension, law.bridgeVolume, law.full);
}

// The liquid bridge's keys, the same for every capillary law.
std::vector<LawParameterKey> bridgeKeys() {
  return {
      {"surface_tension", "N/m", 1, false, 0, closed, 1, closed, "gamma, liquid surface tension",
       [](C&, B& b) -> double& { return b.surfaceTension; }},
      {"contact_angle_deg", "degree", 1, true, 0, closed, 90, open,
       "theta, wetting angle (required when law is not \"none\")",
       [](C&, B& b) -> double& { return b.contactAngle; }},
      {"bridge_volume_nl", "nl", nl, false, 0, open, 1e6, closed,
       "V_b, liquid volume of one bridge (required when law is not \"none\")",
       [](C&, B& b) -> double& { return b.bridgeVolume; }},
  };
}

std::vector<ContactLawRow> makeRows() {
  const char* contact = "material.contact";
  const char* capillary = "material.capillary";
  const LawKind mech = LawKind::mechanical, cap = LawKind::capillary;
  const CapillaryLaw dry = CapillaryLaw::none;
  return {
      // name, kind, table, capillary variant, keys, reach, bridge force, description
      {"normal_spring_dashpot", mech, contact, dry,
       {{"normal_stiffness", "N/m", 1, false, 0, open, huge, closed, "k_n, normal spring (Eq. 8)",
         [](C& c, B&) -> double& { return c.normal.stiffness; }},
        {"normal_damping", "kg/s", 1, false, 0, closed, 1e3, closed, "gamma_n, normal dashpot (Eq. 8)",
         [](C& c, B&) -> double& { return c.normal.damping; }}},
       touching, nullptr, "Eq. 8"},
      {"tangential_spring_coulomb", mech, contact, dry,
       {{"tangential_stiffness", "N/m", 1, false, 0, closed, huge, closed,
         "k_t, tangential spring (Eq. 9)", [](C& c, B&) -> double& { return c.tangential.stiffness; }},
        {"tangential_damping", "kg/s", 1, false, 0, closed, 1e3, closed,
         "gamma_t, tangential dashpot (Eq. 9)", [](C& c, B&) -> double& { return c.tangential.damping; }},
        {"friction_coefficient", "", 1, false, 0, closed, 10, closed,
         "mu_C, Coulomb limit |f_t| <= mu_C f_n (Eq. 10)",
         [](C& c, B&) -> double& { return c.tangential.friction; }}},
       touching, nullptr, "Eq. 9-10"},
      {"rolling_resistance", mech, contact, dry,
       {{"rolling_stiffness", "N/m", 1, false, 0, closed, huge, closed,
         "rolling resistance spring; 0 = off (paper)", [](C& c, B&) -> double& { return c.rolling.stiffness; }},
        {"rolling_friction_coefficient", "", 1, false, 0, closed, 10, closed,
         "Coulomb-type limit of the rolling resistance",
         [](C& c, B&) -> double& { return c.rolling.friction; }}},
       touching, nullptr, "Luding 2008"},
      {"torsion_resistance", mech, contact, dry,
       {{"torsion_stiffness", "N/m", 1, false, 0, closed, huge, closed,
         "torsion resistance spring; 0 = off (paper)", [](C& c, B&) -> double& { return c.torsion.stiffness; }},
        {"torsion_friction_coefficient", "", 1, false, 0, closed, 10, closed,
         "Coulomb-type limit of the torsion resistance",
         [](C& c, B&) -> double& { return c.torsion.friction; }}},
       touching, nullptr, "Luding 2008"},
      {"none", cap, capillary, CapillaryLaw::none, {}, touching, nullptr, "dry"},
      {"willett_simple", cap, capillary, CapillaryLaw::willettSimple, bridgeKeys(), bridgeReach,
       willettSimpleBridge, "Eq. 11"},
      {"willett_full", cap, capillary, CapillaryLaw::willettFull, bridgeKeys(), bridgeReach,
       willettFullBridge, "Willett et al. (2000) appendix closed form"},
  };
}

}  // namespace

const std::vector<ContactLawRow>& contactLaws() {
  static const std::vector<ContactLawRow> rows = makeRows();
  return rows;
}

const ContactLawRow& capillaryLawRow(CapillaryLaw law) {
  for (const ContactLawRow& row : contactLaws())
    if (row.kind == LawKind::capillary && row.capillary == law) return row;
  throw std::logic_error("capillaryLawRow: a capillary law without a row in contactLaws.cpp");
}

}  // namespace wetgran::dem
