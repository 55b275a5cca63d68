// A small OpenFOAM mesh for the viscosity-model tests: a unit box of 4 x 4 x 2
// hexahedra made by blockMesh in a temporary case folder, with helpers to set a
// velocity of uniform simple shear and a prescribed pressure.
#pragma once

#include "fvCFD.H"
#include "IStringStream.H"

#include <memory>
#include <string>

namespace wetgranTest {

class FoamTestMesh {
public:
  // Makes the case folder and the mesh; empty error() when all went well.
  FoamTestMesh();
  ~FoamTestMesh();

  const std::string& error() const { return error_; }
  const std::string& caseDir() const { return caseDir_; }
  Foam::fvMesh& mesh() { return *mesh_; }
  Foam::Time& time() { return *time_; }

  // U = (G y, 0, 0) in cells and on the boundary: strainRate() = G exactly.
  Foam::volVectorField& shearVelocity(double G);
  // The pressure, registered as "p", p = p0 + p1 z (cells and faces).
  Foam::volScalarField& pressure(const Foam::dimensionSet& dims, double p0, double p1);
  Foam::surfaceScalarField& flux();

  // A dictionary from OpenFOAM dictionary text.
  static Foam::dictionary dict(const std::string& text);

private:
  std::string caseDir_;
  std::string error_;
  std::unique_ptr<Foam::Time> time_;
  std::unique_ptr<Foam::fvMesh> mesh_;
  std::unique_ptr<Foam::volVectorField> U_;
  std::unique_ptr<Foam::volScalarField> p_;
  std::unique_ptr<Foam::surfaceScalarField> phi_;
};

}  // namespace wetgranTest
