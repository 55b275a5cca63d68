#pragma once
// The velocity and pressure a viscosity model reads, as they might be while the core box
// fills: a jet from the nozzle spreading downwards, two drifting vortices and a small
// ripple; interFoam's pressure in Pa (hydrostatic with a varying fill, slightly negative
// near the top, so the pressure floor acts). Each update k is another instant (the
// phase runs once round the period), so every update sees new fields and nothing a
// model might keep from the last call is valid. Boundary values are those of the same
// field at the face centres, zero on walls; empty patches (2D) hold none.
#include "fvCFD.H"

namespace wetgran::bench {

class FlowState {
 public:
  // period: updates per cycle of the phase.
  FlowState(Foam::fvMesh& mesh, int period);

  // Sets U and p to update k's instant (not timed by the benchmark).
  void setInstant(int k);

  const Foam::volVectorField& U() const { return U_; }
  const Foam::volScalarField& p() const { return p_; }
  const Foam::surfaceScalarField& phi() const { return phi_; }

 private:
  Foam::fvMesh& mesh_;
  int period_;
  Foam::volVectorField U_;
  Foam::volScalarField p_;
  Foam::surfaceScalarField phi_;
  // The box: its width, its top and the nozzle's axis, from the mesh's bounds [m].
  double xMin_, xMax_, yMin_, yMax_, xNozzle_;
};

}  // namespace wetgran::bench
