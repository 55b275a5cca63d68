#!/bin/bash
# Test: Allsweep + wetgran-fit end to end. A power-law fluid (eta = K gammaDot^-alpha,
# n = 1 - alpha) in the Couette case (one cell high, symmetry ends) gives a flow curve
# eta_g(gammaDot_g) that is itself an exact power law: wetgran-fit powerlaw on
# sweep/<label>/flowCurve.csv must return alpha and the global consistency
#   K_g = tau_g/gammaDot_g^n = K [2 b/(ri n (ri^(-2/n) - ro^(-2/n)))]^n / ro^2
# (tau_g = M/(2 pi ro^2 L), gammaDot_g = Omega ri/b) within 0.5 % and 1e-3.
#   couetteSweepFit.sh CASE_DIR WORK_DIR WETGRAN_FIT
# Exit 77 (ctest SKIP_RETURN_CODE) where OpenFOAM, the wetgran library or wetgran-fit is missing.
set -u
src=$1; work=$2; fit=${3:-}
. "$(dirname "$0")/couetteTest.sh"
couetteTestSetUp simpleFoam blockMesh
[ -x "$fit" ] || skip "wetgran-fit not built"
couetteTestCopy
K=300; alpha=0.6
cat > thinning.rule <<RULE
FoamFile { version 2.0; format ascii; class dictionary; object flowRule; }
granularPowerLawCoeffs { K K [1 -1 -1 0 0 0 0] $K; alpha $alpha; gammaDotRef gammaDotRef [0 0 -1 0 0 0 0] 1; }
RULE
WETGRAN_FIT=$fit ./Allsweep ends=symmetry model=granularPowerLaw flowRule=thinning.rule \
    sweepRates="0.5 5 50" nr=24 radialGrading=2 iterations=400 tolerance=1e-6 label=fitCheck \
    > "$work/log.Allsweep" 2>&1 || { cat "$work/log.Allsweep"; fail "Allsweep failed"; }
out=sweep/fitCheck
head -n 1 "$out/flowCurve.csv" | grep -qx 'gammadot_g\[1/s\],tau_g\[Pa\],eta_g\[Pa s\],p_e\[Pa\]' \
    || fail "flowCurve.csv header is not the rheometer CSV header: $(head -n 1 "$out/flowCurve.csv")"
[ "$(wc -l < "$out/flowCurve.csv")" -eq 4 ] || fail "flowCurve.csv should hold 3 speeds"
[ -s "$out/flowCurve.png" ] || fail "no flowCurve.png"
[ -f "$out/fitSummary.txt" ] || { cat "$work/log.Allsweep"; fail "Allsweep ran no fit"; }
cat "$out/fitSummary.txt"
. ./parameters
Kfit=$(sed -n 's/^ *K .*\] *\([-+0-9.eE]*\);.*/\1/p' "$out/fit/flowRule")
afit=$(sed -n 's/^ *alpha *\([-+0-9.eE]*\);.*/\1/p' "$out/fit/flowRule")
awk -v K="$K" -v alpha="$alpha" -v Kf="$Kfit" -v af="$afit" -v ri="$ri" -v b=0.010 'BEGIN {
    n = 1 - alpha; ro = ri + b
    Kg = K*(2*b/(ri*n*(ri^(-2/n) - ro^(-2/n))))^n/ro^2
    eK = (Kf - Kg)/Kg; ea = af - alpha
    printf "fit K = %s (closed form %.6g, %+.2e), alpha = %s (%g, %+.2e)\n", Kf, Kg, eK, af, alpha, ea
    exit ((eK < 0 ? -eK : eK) <= 5e-3 && (ea < 0 ? -ea : ea) <= 1e-3 ? 0 : 1) }' \
    || fail "the fitted power law is not the fluid's"
echo "PASSED"
