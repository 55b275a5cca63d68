#!/bin/bash
# Test: cases/couetteViscometer (wet geometry, muI, coarse 12 x 12 mesh) gives the
# same torque on 2 MPI ranks (decomposePar simple, mpirun -np 2) as serially,
# within 1e-6 relative, both runs converged to a torque change below 1e-6 over
# their last 60 iterations.
#   couetteParallel.sh CASE_DIR WORK_DIR
# Exit 77 (ctest SKIP_RETURN_CODE) where OpenFOAM, mpirun or the wetgran library is missing.
set -u
src=$1; work=$2
. "$(dirname "$0")/couetteTest.sh"
couetteTestSetUp simpleFoam decomposePar
command -v mpirun > /dev/null || skip "mpirun not installed: apt-get install openmpi-bin"
couetteTestCopy

settings="model=muI nr=12 nz=12 iterations=600 tolerance=1e-6"
./Allrun $settings np=1 > "$work/log.Allrun.serial" 2>&1 || { cat "$work/log.Allrun.serial"; fail "serial run failed"; }
serial=$(tail -n 1 flowPoint.csv | cut -d, -f3)
./Allrun $settings np=2 > "$work/log.Allrun.parallel" 2>&1 || { cat "$work/log.Allrun.parallel"; fail "parallel run failed"; }
parallel=$(tail -n 1 flowPoint.csv | cut -d, -f3)
awk -v s="$serial" -v p="$parallel" 'BEGIN {
    d = (p - s)/s; if (d < 0) d = -d
    printf "torque serial %.10g N m, 2 ranks %.10g N m, relative difference %.2e\n", s, p, d
    exit (d <= 1e-6 ? 0 : 1) }' || fail "parallel torque differs from the serial one by more than 1e-6"
echo "PASSED"
