#pragma once
// The one table of contact laws: each row names a law, the functions the engine calls
// for it, its parameters and its configuration keys. The TOML keys of
// [material.contact] and [material.capillary] are made from these rows
// (dem/config/configKeys.cpp), the law choice `material.capillary.law` lists the
// capillary rows' names, and the engine asks a row for its reach.
//
// Every law is one header of stateless functions of scalars with its parameters
// struct (normalSpringDashpot.hpp, tangentialForce.hpp, rollingResistance.hpp,
// torsionResistance.hpp, willettSimple.hpp, willettFull.hpp; the liquid bridge's
// parameters and rupture distance in ruptureDistance.hpp). The pair kernel, the
// planar walls and the contact records all call those functions. How to add a law:
// docs/architecture.md.
#include <vector>

#include "dem/interaction/normalSpringDashpot.hpp"
#include "dem/interaction/rollingResistance.hpp"
#include "dem/interaction/ruptureDistance.hpp"
#include "dem/interaction/tangentialForce.hpp"
#include "dem/interaction/torsionResistance.hpp"

namespace wetgran::dem {

struct PairLaw;  // the pair kernel's constants of the chosen laws (pairForceKernel.hpp)

// The mechanical laws of a contact (Eq. 8-10, rolling and torsion), always on.
struct ContactParameters {
  NormalSpringDashpotParameters normal;   // Eq. 8
  TangentialSpringParameters tangential;  // Eq. 9-10
  RollingResistanceParameters rolling;    // zero by default (paper 3.2)
  TorsionResistanceParameters torsion;    // zero by default
};

// Which closed form gives the bridge force: the rows of kind `capillary` (contactLaws.cpp).
enum class CapillaryLaw {
  none,           // dry material
  willettSimple,  // Eq. 11 (paper)
  willettFull,    // Willett et al. 2000, appendix: full closed-form approximation
};

// Liquid bridges (Eq. 11-12): the bridge's parameters and the chosen law.
struct CapillaryParameters : LiquidBridgeParameters {
  CapillaryLaw law = CapillaryLaw::none;
};

// One configuration key of a law parameter, in the file's units.
struct LawParameterKey {
  const char* name;         // leaf key in the law's TOML table
  const char* unit;         // as written in the file
  double toSI;              // SI value = file value * toSI (not for degrees)
  bool degrees;             // file value in degrees, parameter in radians (x * pi / 180)
  double min;               // allowed range
  bool minOpen;
  double max;
  bool maxOpen;
  const char* description;
  double& (*field)(ContactParameters&, CapillaryParameters&);
};

enum class LawKind { mechanical, capillary };

struct ContactLawRow {
  const char* name;           // the law's name; for capillary laws the TOML value
  LawKind kind;
  const char* table;          // TOML table of its keys: "material.contact", "material.capillary"
  CapillaryLaw capillary;     // capillary rows: the kernel variant it selects
  std::vector<LawParameterKey> keys;  // keys shared by two rows are listed by both
  // How far beyond touching the law acts for the smallest radius [m] (0 = touching).
  double (*reach)(const CapillaryParameters&, double smallestRadius);
  // Capillary rows: the bridge force for a gap s (<= 0 in contact) and bridge radius,
  // as the contact records and the kernel's scalar pass evaluate it; null for none.
  double (*bridgeForce)(const PairLaw&, double gap, double bridgeRadius);
  const char* description;    // capillary rows: its meaning in the law choice key
};

const std::vector<ContactLawRow>& contactLaws();

// The capillary row of a law.
const ContactLawRow& capillaryLawRow(CapillaryLaw law);

}  // namespace wetgran::dem
