#pragma once
// The core-box case's own mesh, made outside the repository: a temporary case folder
// with the case's caseParameters, its mesh script (scripts/makeBlockMeshDict.sh, with
// the cell size of the benchmark), its system/fvSchemes and fvSolution (so the gradient
// of U is the case's scheme) and its constant/flowRules, then blockMesh. The timing
// reads the mesh and the flow rules from there.
#include "fvCFD.H"

#include <memory>
#include <string>

namespace wetgran::bench {

class CoreBoxMesh {
 public:
  // caseDir: cases/coreBoxFilling (or a copy); cellSizeMM <= 0: the case's cellSize.
  // Throws std::runtime_error naming what failed (missing file, script or blockMesh
  // error with the end of its log).
  CoreBoxMesh(const std::string& caseDir, double cellSizeMM, bool keep);
  ~CoreBoxMesh();
  CoreBoxMesh(const CoreBoxMesh&) = delete;
  CoreBoxMesh& operator=(const CoreBoxMesh&) = delete;

  Foam::fvMesh& mesh() { return *mesh_; }
  const std::string& workDir() const { return workDir_; }
  double cellSizeMM() const { return cellSizeMM_; }

  // The phase dictionary a two-phase solver would hand to viscosityModel::New: the
  // case's first phase (sand) of constant/transportProperties with its transportModel
  // and coefficients replaced by those of constant/flowRules/<rule>; its rho kept.
  Foam::dictionary phaseDictForRule(const std::string& rule) const;

 private:
  // The case folder's files and blockMesh; throws on failure.
  void makeCase(double cellSizeMM);

  std::string caseDir_;
  std::string workDir_;
  double cellSizeMM_ = 0;
  bool keep_ = false;
  std::unique_ptr<Foam::Time> time_;
  std::unique_ptr<Foam::fvMesh> mesh_;
};

}  // namespace wetgran::bench
