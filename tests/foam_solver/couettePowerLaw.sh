#!/bin/bash
# Test: cases/couetteViscometer with power-law fluids (granularPowerLaw,
# eta = K gammaDot^-alpha, index n = 1 - alpha) reproduces the analytic torque of
# annular Couette flow within 2 %, for n = 1 and n = 0.5, at two speeds each.
#   couettePowerLaw.sh CASE_DIR WORK_DIR
# Reduced form: one cell high with symmetry planes at the ends (no end effects),
# 24 cells across the gap. Analytic (torque per height L, inner radius ri, outer ro):
#   M = 2 pi K L [2 Omega / (n (ri^(-2/n) - ro^(-2/n)))]^n
# Exit 77 (ctest SKIP_RETURN_CODE) where OpenFOAM or the wetgran library is missing.
set -u
src=$1; work=$2
. "$(dirname "$0")/couetteTest.sh"
couetteTestSetUp simpleFoam blockMesh
couetteTestCopy

writeRule() {  # name K alpha
    cat > "$1" <<RULE
FoamFile { version 2.0; format ascii; class dictionary; object flowRule; }
granularPowerLawCoeffs
{
    K           K [1 -1 -1 0 0 0 0] $2;
    alpha       $3;
    gammaDotRef gammaDotRef [0 0 -1 0 0 0 0] 1;
}
RULE
}
writeRule newtonian.rule 50 0
writeRule thinning.rule 200 0.5

status=0
for run in "newtonian.rule 50 0 1" "newtonian.rule 50 0 40" "thinning.rule 200 0.5 1" "thinning.rule 200 0.5 40"; do
    set -- $run
    rule=$1; K=$2; alpha=$3; rate=$4
    ./Allrun ends=symmetry model=granularPowerLaw flowRule="$rule" gammaDotG="$rate" \
        nr=24 radialGrading=2 iterations=400 tolerance=1e-6 > "$work/log.Allrun.$rule.$rate" 2>&1 \
        || { cat "$work/log.Allrun.$rule.$rate"; fail "Allrun ($rule, gammaDot_g = $rate) failed"; }
    . ./parameters
    line=$(tail -n 1 flowPoint.csv)
    awk -F, -v K="$K" -v alpha="$alpha" -v ri="$ri" -v b=0.010 -v h="$h" -v rule="$rule" '
    {
        pi = atan2(0, -1); n = 1 - alpha; ro = ri + b; Om = $2; M = $3
        Ma = 2*pi*K*h*(2*Om/(n*(ri^(-2/n) - ro^(-2/n))))^n
        err = (M - Ma)/Ma
        printf "%s n = %g, gammaDot_g = %g /s: torque %.6g N m, analytic %.6g N m, error %+.2e\n", rule, n, $1, M, Ma, err
        exit ((err < 0 ? -err : err) <= 0.02 ? 0 : 1)
    }' <<< "$line" || status=1
done
[ $status -eq 0 ] || fail "torque off the analytic power-law Couette torque by more than 2 %"
echo "PASSED"
