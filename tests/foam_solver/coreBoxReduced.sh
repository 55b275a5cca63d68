#!/bin/bash
# Test: the reduced core-box filling (cases/coreBoxFilling, Allrun -reduced:
# coarse mesh; a shot by pressure through screened vents by default) keeps the sand
# in the box, conserves and bounds it.
#   coreBoxReduced.sh CASE_DIR WORK_DIR FLOW_RULE [END_TIME [FILL [OPEN_AREA]]]
# Runs a copy of the case in WORK_DIR with constant/flowRules/FLOW_RULE (to END_TIME,
# default the reduced end time) and checks
#   - the run reached the end time;
#   - the screens hold the sand: sand out through the vents < 0.1 % of the shot;
#   - sand conservation: |shot - V_vents - V_domain| <= 1e-6 of the shot at every time
#     step with sand in the box (shot: the sand in reservoir and nozzle at t = 0 plus
#     what came through the inlet; V_domain the sand in box, nozzle and reservoir);
#   - boundedness: -1e-6 <= alpha.sand <= 1 + 1e-6 in every cell at every time step
#     (with p_rgh solved to 1e-11; at 1e-8 the flux's divergence left up to 1 + 3e-6,
#     docs/core-box-filling.md, "Checks");
#   - the box is being filled: the fill fraction reached FILL (default 0.05; the
#     Newtonian fluid, the slowest, is at 0.06 by the reduced end time);
#   - with OPEN_AREA (the screens' f, set in the copy): the screen's law, Idelchik's
#     p_c = zeta rho_a/2 (q/(A f))^2 of screenedVent, in the probe beside each vent
#     (p_c, in the box cell in front of it) against the vent's air flow q (A its face
#     area), within 3 % + 2 Pa wherever that cell is air (alpha < 1e-3) and p_c > 50 Pa.
# Exit 77 (ctest SKIP_RETURN_CODE) where OpenFOAM, or the wetgran libraries, are not there.
set -u
src=$1; work=$2; rule=$3; tEndOpt=${4:-}; fillGoal=${5:-0.05}; openArea=${6:-}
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
# only the libraries this build made (ctest passes WETGRAN_FOAM_LIB), never another checkout's;
# the screened vents need the boundary-condition library beside it
{ [ -n "${WETGRAN_FOAM_LIB:-}" ] && wetgranFoamLibrary 2> /dev/null \
    && [ -f "$(dirname "$WETGRAN_FOAM_LIB")/libwetgranBoundaryConditions.so" ]; } \
    || skip "the case's screened vents (and flow rule $rule, transportModel $model) need the wetgran libraries (build with -DWETGRAN_OPENFOAM=ON)"

rm -rf "$work" && mkdir -p "$work" && cp -r "$src" "$work/case" || fail "cannot copy the case to $work"
cd "$work/case" && ./Allclean
[ -n "$openArea" ] && sed -i "s/^ventOpenArea=.*/ventOpenArea=$openArea/" caseParameters
start=$(date +%s)
endOpt=""; [ -n "$tEndOpt" ] && endOpt="-endTime $tEndOpt"
./Allrun -reduced -noPictures -flowRule "$rule" $endOpt > Allrun.log 2>&1 || { tail -30 Allrun.log; fail "Allrun -reduced failed (log in $work/case)"; }
echo "reduced run with flow rule $rule: $(( $(date +%s) - start )) s wall"
cat postProcessing/fill/summary.txt

. ./caseParameters; . system/geometrySummary
tEnd=${tEndOpt:-$reducedEndTime}
csv=postProcessing/fill/fillFraction.csv
awk -F, -v Vbox=$boxVolume -v tEnd=$tEnd -v goal=$fillGoal '
    NR == 1 { next }
    { t = $1; shot = $4; Vout = $5; err = $7 + 0; lo = $8; hi = $9; f = $3; n++
      if ($2 > 1e-3 * Vbox) { e = err < 0 ? -err : err; if (e > m1) { m1 = e; t1 = t } }
      if (f > fmax) { fmax = f; if (tGoal == "" && f >= goal) tGoal = t }
      if (n == 1 || lo < amin) { amin = lo; tmin = t }; if (n == 1 || hi > amax) { amax = hi; tmax = t } }
    END {
        bad = 0
        printf "end time %g s (expected %g), fill fraction %.4f, highest %.4f\n", t, tEnd, f, fmax
        printf "sand out through the vents: %.3e of the shot (limit 1e-3)\n", Vout / shot
        printf "conservation: max %.3e of the shot at t = %g s (limit 1e-6)\n", m1, t1
        printf "alpha.sand min %.3e at t = %g s, max 1 + %.3e at t = %g s (limit 1e-6)\n", amin, tmin, amax - 1, tmax
        if (tGoal != "") printf "fill fraction %g reached at t = %g s\n", goal, tGoal
        if (t < tEnd * (1 - 1e-6)) { print "FAILED: the run stopped before the end time"; bad = 1 }
        if (Vout > 1e-3 * shot) { print "FAILED: more than 0.1 % of the shot left through the vents"; bad = 1 }
        if (m1 > 1e-6) { print "FAILED: sand not conserved within 1e-6 of the shot"; bad = 1 }
        if (amin < -1e-6 || amax > 1 + 1e-6) { print "FAILED: alpha.sand out of [0, 1] by more than 1e-6"; bad = 1 }
        if (fmax < goal) { printf "FAILED: the fill fraction did not reach %g\n", goal; bad = 1 }
        exit bad
    }' $csv || fail "checks on $work/case/$csv"
if [ -n "$openArea" ]; then
    # the probes' alpha.sand (same rows as their p) tells where the cell beside a vent is air
    pa=$(ls -d postProcessing/ventProbes/*/ | sort -t/ -k3 -g | head -1)alpha.sand
    paste -d, postProcessing/fill/ventFlows.csv postProcessing/fill/ventPressures.csv \
        <(awk '/^#/ { next } { if ($1 + 0 <= last) next; last = $1 + 0; printf "%s", $2; for (i = 3; i <= NF; i++) printf ",%s", $i; printf "\n" }' "$pa" | sed '1i alpha') \
    | awk -F, -v nv=$nVents -v f=$openArea -v zeta=$ventLossCoefficient -v A=$(awk -v w=$ventWidth -v h=$cellSizeMM 'BEGIN { print w * h * 1e-6 }') '
        NR == 1 { next }
        $1 != $(2 * nv + 2) { skipped++; next }     # the rows of one time step
        { for (k = 1; k <= nv; k++) {
              q = $(2 * k); pc = $(2 * nv + 2 + k); a = $(2 * nv + 2 + nv + 2 + 1 + k - 1)
              if (a < 1e-3 && pc > 50) {
                  want = zeta * 0.6 * (q / (A * f))^2; d = pc - want; d = d < 0 ? -d : d; n++
                  if (d - 2 > worst) { worst = d - 2; rel = d / want; tw = $1; kw = k; pw = pc; ww = want }
                  if (d > 0.03 * want + 2) bad++
              } } }
        END {
            printf "screen law at %d (vent, time) pairs: worst |p_c - zeta rho_a/2 (q/(A f))^2| = %.3g of the law (vent%d, t = %g s: %.1f Pa against %.1f Pa; limit 3 %% + 2 Pa)\n", n, rel, kw, tw, pw, ww
            if (n < 20) { print "FAILED: fewer than 20 pairs to compare"; exit 1 }
            if (bad) { printf "FAILED: %d pairs off the screen law\n", bad; exit 1 }
        }' || fail "screen law on $work/case"
fi
echo "PASSED"
