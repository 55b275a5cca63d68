#pragma once
// A small wet sector for tests of the split-bottom protocol: ~200 free particles, two
// threads, fill -> settle -> shear in a few thousand steps (seconds to run).
#include "dem/config/parameters.hpp"

namespace wetgran::dem::testing {

inline RunConfig smallWetCell() {
  RunConfig c;
  c.threads = 2;
  c.cell.innerRadius = 10e-3;
  c.cell.splitRadius = 20e-3;
  c.cell.outerRadius = 30e-3;
  c.cell.fillHeight = 4.5e-3;
  c.cell.sectorAngle = Angle::fromDegrees(45.0);
  c.cell.rotationFrequency = 0.5;
  c.material.capillary.law = CapillaryLaw::willettSimple;
  c.material.capillary.bridgeVolume = 4.2e-12;
  c.material.contact.tangential.friction = 0.3;
  c.protocol.fill = FillMethod::randomInsertion;
  c.protocol.maxSettleTime = 0.02;
  c.protocol.shearDuration = 0.02;
  c.protocol.resortInterval = 50;
  return c;
}

}  // namespace wetgran::dem::testing
