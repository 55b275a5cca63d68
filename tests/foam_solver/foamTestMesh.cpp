#include "foamTestMesh.hpp"

#include "fvcFlux.H"

#include <cstdlib>
#include <fstream>
#include <unistd.h>

namespace wetgranTest {
namespace {

const char* kHeader =
    "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n";

void writeDict(const std::string& path, const std::string& object, const std::string& body) {
  std::ofstream out(path);
  char head[256];
  std::snprintf(head, sizeof head, kHeader, object.c_str());
  out << head << body;
}

}  // namespace

FoamTestMesh::FoamTestMesh() {
  // Debian's OpenFOAM finds its etc/controlDict through WM_PROJECT_DIR.
  setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 0);
  setenv("FOAM_ETC", "/usr/share/openfoam/etc", 0);

  char tmpl[] = "/tmp/wetgranFoamTest.XXXXXX";
  if (!mkdtemp(tmpl)) {
    error_ = "cannot make a temporary case folder";
    return;
  }
  caseDir_ = tmpl;
  const std::string sys = caseDir_ + "/system";
  if (std::system(("mkdir -p " + sys + " " + caseDir_ + "/constant").c_str()) != 0) {
    error_ = "cannot make " + sys;
    return;
  }
  writeDict(sys + "/controlDict", "controlDict",
            "application none; startFrom startTime; startTime 0; stopAt endTime; endTime 1;\n"
            "deltaT 1; writeControl timeStep; writeInterval 1;\n");
  writeDict(sys + "/fvSchemes", "fvSchemes",
            "ddtSchemes { default steadyState; } gradSchemes { default Gauss linear; }\n"
            "divSchemes { default none; } laplacianSchemes { default Gauss linear corrected; }\n"
            "interpolationSchemes { default linear; } snGradSchemes { default corrected; }\n");
  writeDict(sys + "/fvSolution", "fvSolution", "solvers {}\n");
  writeDict(sys + "/blockMeshDict", "blockMeshDict",
            "scale 1; vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));\n"
            "blocks (hex (0 1 2 3 4 5 6 7) (4 4 2) simpleGrading (1 1 1));\n"
            "edges (); boundary (walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4)\n"
            "(3 7 6 2) (0 3 2 1) (4 5 6 7)); }); mergePatchPairs ();\n");
  const std::string cmd = "blockMesh -case " + caseDir_ + " > " + caseDir_ + "/log.blockMesh 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    error_ = "blockMesh failed (see " + caseDir_ + "/log.blockMesh)";
    return;
  }

  const Foam::fileName root(Foam::fileName(caseDir_).path());
  const Foam::fileName caseName(Foam::fileName(caseDir_).name());
  time_ = std::make_unique<Foam::Time>(Foam::Time::controlDictName, root, caseName);
  mesh_ = std::make_unique<Foam::fvMesh>(Foam::IOobject(Foam::fvMesh::defaultRegion,
                                                        time_->timeName(), *time_,
                                                        Foam::IOobject::MUST_READ));
}

FoamTestMesh::~FoamTestMesh() {
  phi_.reset();
  p_.reset();
  U_.reset();
  mesh_.reset();
  time_.reset();
  if (!caseDir_.empty()) std::system(("rm -rf " + caseDir_).c_str());
}

Foam::volVectorField& FoamTestMesh::shearVelocity(double G) {
  using namespace Foam;
  if (!U_) {
    U_ = std::make_unique<volVectorField>(
        IOobject("U", time_->timeName(), *mesh_, IOobject::NO_READ, IOobject::NO_WRITE),
        *mesh_, dimensionedVector(dimVelocity, Zero));
  }
  // A linear field with its exact face values: Gauss linear gives grad U exactly.
  const volVectorField& C = mesh_->C();
  forAll(C, i) { (*U_)[i] = vector(G*C[i].y(), 0, 0); }
  forAll(U_->boundaryFieldRef(), patchi) {
    fvPatchVectorField& pf = U_->boundaryFieldRef()[patchi];
    const vectorField& Cf = C.boundaryField()[patchi];
    forAll(pf, facei) { pf[facei] = vector(G*Cf[facei].y(), 0, 0); }
  }
  return *U_;
}

Foam::volScalarField& FoamTestMesh::pressure(const Foam::dimensionSet& dims, double p0, double p1) {
  using namespace Foam;
  if (!p_ || p_->dimensions() != dims) {
    p_.reset();
    p_ = std::make_unique<volScalarField>(
        IOobject("p", time_->timeName(), *mesh_, IOobject::NO_READ, IOobject::NO_WRITE),
        *mesh_, dimensionedScalar(dims, Zero));
  }
  const volVectorField& C = mesh_->C();
  forAll(C, i) { (*p_)[i] = p0 + p1*C[i].z(); }
  forAll(p_->boundaryFieldRef(), patchi) {
    fvPatchScalarField& pf = p_->boundaryFieldRef()[patchi];
    const vectorField& Cf = C.boundaryField()[patchi];
    forAll(pf, facei) { pf[facei] = p0 + p1*Cf[facei].z(); }
  }
  return *p_;
}

Foam::surfaceScalarField& FoamTestMesh::flux() {
  using namespace Foam;
  if (!phi_) {
    phi_ = std::make_unique<surfaceScalarField>(
        IOobject("phi", time_->timeName(), *mesh_, IOobject::NO_READ, IOobject::NO_WRITE),
        fvc::flux(*U_));
  }
  return *phi_;
}

Foam::dictionary FoamTestMesh::dict(const std::string& text) {
  Foam::IStringStream is(text);
  return Foam::dictionary(is);
}

}  // namespace wetgranTest
