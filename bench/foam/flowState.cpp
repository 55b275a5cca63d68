#include "bench/foam/flowState.hpp"

#include "wallFvPatch.H"

#include <cmath>

namespace wetgran::bench {
namespace {

Foam::IOobject fieldIo(const char* name, Foam::fvMesh& mesh) {
  return Foam::IOobject(name, mesh.time().timeName(), mesh, Foam::IOobject::NO_READ,
                        Foam::IOobject::NO_WRITE);
}

constexpr double kPi = 3.14159265358979323846;
constexpr double kJetSpeed = 2.0;        // the case's inlet velocity [m/s]
constexpr double kBulkDensity = 1400.0;  // the sand mixture's rho [kg/m3]
constexpr double kGravity = 9.81;        // [m/s2]

}  // namespace

FlowState::FlowState(Foam::fvMesh& mesh, int period)
    : mesh_(mesh),
      period_(period > 0 ? period : 1),
      U_(fieldIo("U", mesh), mesh, Foam::dimensionedVector(Foam::dimVelocity, Foam::Zero)),
      p_(fieldIo("p", mesh), mesh, Foam::dimensionedScalar(Foam::dimPressure, Foam::Zero)),
      phi_(fieldIo("phi", mesh), mesh,
           Foam::dimensionedScalar(Foam::dimVelocity * Foam::dimArea, Foam::Zero)) {
  const Foam::boundBox& bb = mesh.bounds();
  xMin_ = bb.min().x();
  xMax_ = bb.max().x();
  yMin_ = bb.min().y();
  yMax_ = bb.max().y();
  xNozzle_ = 0.5 * (xMin_ + xMax_);
  setInstant(0);
}

void FlowState::setInstant(int k) {
  const double phase = 2 * kPi * double(k % period_) / double(period_);
  const double L = xMax_ - xMin_, H = yMax_ - yMin_;
  auto velocity = [&](const Foam::vector& c) {
    const double depth = (yMax_ - c.y()) / H;  // 0 at the nozzle's top, 1 at the bottom
    const double halfWidth = 0.05 * L * (1 + 4 * depth);
    const double r = (c.x() - xNozzle_) / halfWidth;
    const double jet = -kJetSpeed * (1 + 0.3 * std::sin(phase)) * std::exp(-r * r) / (1 + 2 * depth);
    // Two cells of recirculation that drift sideways with the phase.
    const double sx = kPi * (2 * (c.x() - xMin_) / L + 0.2 * std::sin(phase));
    const double sy = kPi * (c.y() - yMin_) / H;
    const double a = 0.4 * kJetSpeed * std::cos(phase);
    const double ripple = 0.05 * kJetSpeed * std::sin(40 * c.x() / L + 25 * c.y() / H + 3 * phase);
    return Foam::vector(a * std::sin(sx) * std::cos(sy) + ripple,
                        jet - a * 2 * H / L * std::cos(sx) * std::sin(sy), 0);
  };
  auto pressure = [&](const Foam::vector& c) {
    // hydrostatic under a fill level that sways, less a little suction at the top
    const double fill = 0.6 + 0.4 * std::sin(phase + 6 * kPi * (c.x() - xMin_) / L);
    return kBulkDensity * kGravity * (yMax_ - c.y()) * fill - 30.0;
  };

  const Foam::volVectorField& C = mesh_.C();
  forAll(C, i) {
    U_[i] = velocity(C[i]);
    p_[i] = pressure(C[i]);
  }
  forAll(U_.boundaryField(), patchi) {
    Foam::fvPatchVectorField& Up = U_.boundaryFieldRef()[patchi];
    Foam::fvPatchScalarField& pp = p_.boundaryFieldRef()[patchi];
    const Foam::vectorField& Cf = C.boundaryField()[patchi];
    const bool wall = Foam::isA<Foam::wallFvPatch>(mesh_.boundary()[patchi]);
    forAll(Up, facei) {
      Up[facei] = wall ? Foam::vector::zero : velocity(Cf[facei]);
      pp[facei] = pressure(Cf[facei]);
    }
  }
}

}  // namespace wetgran::bench
