#!/bin/bash
# Test: the reduced core-box filling (cases/coreBoxFilling, Allrun -reduced:
# coarse mesh, short shot) conserves and bounds the sand phase.
#   coreBoxReduced.sh CASE_DIR WORK_DIR FLOW_RULE
# Runs a copy of the case in WORK_DIR with constant/flowRules/FLOW_RULE and checks
#   - the run reached the reduced end time;
#   - sand conservation: |Q t - V_vents - V_domain| <= 1 % of Q t at every time with
#     sand in the box, where Q t is the nominal shot (inlet velocity x nozzle area x t),
#     V_vents the sand that left through the vents and V_domain the sand in box + nozzle;
#     and the same with the MULES flux through the inlet in place of Q t;
#   - boundedness: -1e-6 <= alpha.sand <= 1 + 1e-6 in every cell at every time step;
#   - the box is actually being filled (fill fraction > 0.1 at the end).
# Exit 77 (ctest SKIP_RETURN_CODE) where OpenFOAM, or the wetgran library a
# wetgran flow rule needs, is not there.
set -u
src=$1; work=$2; rule=$3
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; exit 1; }
command -v interFoam > /dev/null && command -v blockMesh > /dev/null \
    || skip "OpenFOAM (interFoam, blockMesh) not installed: apt-get install openfoam"
[ -f "$src/constant/flowRules/$rule" ] || fail "no flow rule $src/constant/flowRules/$rule"
model=$(sed -n 's|^ *transportModel *\([A-Za-z]*\);.*|\1|p' "$src/constant/flowRules/$rule" | head -1)
# OpenFOAM's environment and the library, as the cases find them (cases/foamEnvironment.sh);
# the copies of the case below find that file through WETGRAN_SOURCE_DIR.
export WETGRAN_SOURCE_DIR=${WETGRAN_SOURCE_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
. "$WETGRAN_SOURCE_DIR/cases/foamEnvironment.sh"
# only the library this build made (ctest passes WETGRAN_FOAM_LIB), never another checkout's
foamOwnViscosityModel "$model" || { [ -n "${WETGRAN_FOAM_LIB:-}" ] && wetgranFoamLibrary 2> /dev/null; } \
    || skip "flow rule $rule (transportModel $model) needs libwetgranViscosityModels.so (build with -DWETGRAN_OPENFOAM=ON)"

rm -rf "$work" && mkdir -p "$work" && cp -r "$src" "$work/case" || fail "cannot copy the case to $work"
cd "$work/case" && ./Allclean
start=$(date +%s)
./Allrun -reduced -noPictures -flowRule "$rule" > Allrun.log 2>&1 || { tail -30 Allrun.log; fail "Allrun -reduced failed (log in $work/case)"; }
echo "reduced run with flow rule $rule: $(( $(date +%s) - start )) s wall"
cat postProcessing/fill/summary.txt

. ./caseParameters; . system/geometrySummary
csv=postProcessing/fill/fillFraction.csv
Q=$(awk -v U=$inletVelocity -v a=$nozzleX0 -v b=$nozzleX1 -v h=$cellSizeMM 'BEGIN { printf "%.12g", U * (b - a) * h * 1e-6 }')
awk -F, -v Q=$Q -v Vbox=$boxVolume -v tEnd=$reducedEndTime '
    NR == 1 { next }
    { t = $1; Vin = $4; Vout = $5; Vdom = $6; lo = $8; hi = $9; f = $3; n++
      if ($2 > 1e-3 * Vbox) {                       # sand in the box
          e1 = (Q * t - Vout - Vdom) / (Q * t); e1 = e1 < 0 ? -e1 : e1
          e2 = (Vin - Vout - Vdom) / Vin;       e2 = e2 < 0 ? -e2 : e2
          if (e1 > m1) { m1 = e1; t1 = t }; if (e2 > m2) { m2 = e2; t2 = t }
      }
      if (n == 1 || lo < amin) { amin = lo; tmin = t }; if (n == 1 || hi > amax) { amax = hi; tmax = t } }
    END {
        bad = 0
        printf "end time %g s (expected %g), fill fraction %.4f\n", t, tEnd, f
        printf "conservation vs nominal shot Q t: max %.3e at t = %g s (limit 1e-2)\n", m1, t1
        printf "conservation vs inlet MULES flux: max %.3e at t = %g s (limit 1e-2)\n", m2, t2
        printf "alpha.sand min %.3e at t = %g s, max 1 + %.3e at t = %g s (limit 1e-6)\n", amin, tmin, amax - 1, tmax
        if (t < tEnd * (1 - 1e-6)) { print "FAILED: the run stopped before the end time"; bad = 1 }
        if (m1 > 1e-2 || m2 > 1e-2) { print "FAILED: sand not conserved within 1 %"; bad = 1 }
        if (amin < -1e-6 || amax > 1 + 1e-6) { print "FAILED: alpha.sand out of [0, 1] by more than 1e-6"; bad = 1 }
        if (f < 0.1) { print "FAILED: the box is hardly filled (fill fraction < 0.1)"; bad = 1 }
        exit bad
    }' $csv || fail "checks on $work/case/$csv"
echo "PASSED"
