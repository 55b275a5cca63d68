#!/bin/bash
# Test: cases/couetteViscometer with the flow-rule safety checks of foam_solver, on a
# 4 x 4 mesh for 5 iterations (seconds; nothing here is converged or compared):
#   1. a DEM table (strainRateFactor 0.5 in the table) with the case's default
#      (tableStrainRateFactor empty) runs with the table's factor 0.5, not 1;
#   2. the same table with an explicit tableStrainRateFactor=1 stops, naming both;
#   3. granularPowerLaw with alpha = 1.1 (paper Table 1: tau falls with the rate, Eq. 2)
#      warns exactly once in log.simpleFoam that the rule is ill-posed; alpha = 0.9 not.
#   couetteFlowRuleSafety.sh CASE_DIR WORK_DIR
# Exit 77 (ctest SKIP_RETURN_CODE) where OpenFOAM or the wetgran library is missing.
set -u
src=$1; work=$2
. "$(dirname "$0")/couetteTest.sh"
couetteTestSetUp simpleFoam blockMesh
couetteTestCopy
short="nr=4 nz=4 iterations=5 tolerance=1e9"

# The example table as a DEM table would say it: strainRateFactor 0.5.
sed 's/^strainRateFactor 1;.*/strainRateFactor 0.5;/' constant/muTable.example > dem.muTable
grep -q '^strainRateFactor 0.5;' dem.muTable || fail "constant/muTable.example has no strainRateFactor line to edit"

# shellcheck disable=SC2086
./Allrun model=granularTable muTable=dem.muTable $short > "$work/log.default" 2>&1 \
    || { cat "$work/log.default"; fail "Allrun with a DEM table and the default factor failed"; }
grep -q 'granularTable: .*strainRateFactor 0.5$' log.simpleFoam \
    || { grep granularTable log.simpleFoam; fail "the table's strainRateFactor 0.5 was not used"; }
grep -q 'does not say which' log.simpleFoam && fail "a table with its factor was warned about"
echo "1. DEM table, case default: strainRateFactor 0.5 (the table's)"

# shellcheck disable=SC2086
if ./Allrun model=granularTable muTable=dem.muTable tableStrainRateFactor=1 $short > "$work/log.conflict" 2>&1; then
    fail "an explicit tableStrainRateFactor=1 against the table's 0.5 was accepted"
fi
grep -q 'strainRateFactor 1 in .*contradicts strainRateFactor 0.5' log.simpleFoam \
    || { tail -n 20 log.simpleFoam; fail "the conflict is not named"; }
echo "2. DEM table, tableStrainRateFactor=1: stops, naming both factors"

writeRule() {  # file alpha
    cat > "$1" <<RULE
FoamFile { version 2.0; format ascii; class dictionary; object flowRule; }
granularPowerLawCoeffs
{
    K           K [1 -1 -1 0 0 0 0] 1807;
    alpha       $2;
    gammaDotRef gammaDotRef [0 0 -1 0 0 0 0] 1;
}
RULE
}
for alpha in 1.1 0.9; do
    writeRule "alpha$alpha.rule" "$alpha"
    # shellcheck disable=SC2086
    ./Allrun model=granularPowerLaw flowRule="alpha$alpha.rule" $short > "$work/log.alpha$alpha" 2>&1 \
        || { cat "$work/log.alpha$alpha"; fail "Allrun with alpha = $alpha failed"; }
    count=$(grep -c 'ill-posed' log.simpleFoam)
    want=$([ "$alpha" = 1.1 ] && echo 1 || echo 0)
    [ "$count" -eq "$want" ] || { grep -B3 -A3 'ill-posed' log.simpleFoam; fail "alpha = $alpha: $count ill-posed warnings in log.simpleFoam, expected $want"; }
    echo "3. granularPowerLaw alpha = $alpha: $count ill-posed warning(s) in log.simpleFoam over 5 iterations"
done
echo "PASSED"
