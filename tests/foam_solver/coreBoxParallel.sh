#!/bin/bash
# Test: the reduced core-box filling run in parallel (decomposePar, mpirun -np 2)
# gives the same fill curve as the serial run.
#   coreBoxParallel.sh CASE_DIR WORK_DIR FLOW_RULE
# Runs the case serial and parallel (Allrun -reduced [-parallel]) and compares the
# fill fraction f(t): the parallel curve, interpolated linearly to every serial
# time step, must agree within 1 % of the serial value wherever f_serial > 0.01,
# and the final fill fractions within 1 %.
# Exit 77 (ctest SKIP_RETURN_CODE) where OpenFOAM or mpirun, or the wetgran
# library a wetgran flow rule needs, is not there.
set -u
src=$1; work=$2; rule=$3
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; exit 1; }
command -v interFoam > /dev/null && command -v decomposePar > /dev/null && command -v reconstructPar > /dev/null \
    || skip "OpenFOAM (interFoam, decomposePar, reconstructPar) not installed: apt-get install openfoam"
command -v mpirun > /dev/null || skip "mpirun not installed"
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

rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"
for mode in serial parallel; do
    cp -r "$src" "$work/$mode" && (cd "$work/$mode" && ./Allclean) || fail "cannot copy the case"
    opt=""; [ $mode = parallel ] && opt=-parallel
    start=$(date +%s)
    (cd "$work/$mode" && ./Allrun -reduced -noPictures -flowRule "$rule" $opt > Allrun.log 2>&1) \
        || { tail -30 "$work/$mode/Allrun.log"; fail "Allrun -reduced $opt failed (log in $work/$mode)"; }
    echo "$mode run: $(( $(date +%s) - start )) s wall, $(grep 'final fill' $work/$mode/postProcessing/fill/summary.txt)"
done
grep -q "^Exec *: interFoam -parallel" "$work/parallel/log.interFoam" && grep -q "nProcs *: 2" "$work/parallel/log.interFoam" \
    || fail "the parallel log does not show interFoam -parallel on 2 processes"

awk -F, '
    FNR == 1 { file++; next }
    file == 1 { n++; ts[n] = $1; fs[n] = $3; next }
    file == 2 { m++; tp[m] = $1; fp[m] = $3 }
    END {
        j = 1; worst = 0; cnt = 0
        for (i = 1; i <= n; i++) {
            if (fs[i] <= 0.01) continue
            while (j < m - 1 && tp[j + 1] < ts[i]) j++
            if (ts[i] < tp[j] || ts[i] > tp[j + 1]) continue
            w = (ts[i] - tp[j]) / (tp[j + 1] - tp[j]); f = fp[j] + w * (fp[j + 1] - fp[j])
            d = (f - fs[i]) / fs[i]; d = d < 0 ? -d : d; cnt++
            if (d > worst) { worst = d; tw = ts[i] }
        }
        dEnd = (fp[m] - fs[n]) / fs[n]; dEnd = dEnd < 0 ? -dEnd : dEnd
        printf "serial %d, parallel %d time steps; compared at %d times\n", n, m, cnt
        printf "fill curve: max relative difference %.3e at t = %g s (limit 1e-2)\n", worst, tw
        printf "final fill fraction: serial %.6f, parallel %.6f, relative difference %.3e\n", fs[n], fp[m], dEnd
        if (cnt < 10) { print "FAILED: too few comparable times"; exit 1 }
        if (worst > 1e-2 || dEnd > 1e-2) { print "FAILED: parallel fill curve differs by more than 1 %"; exit 1 }
    }' "$work/serial/postProcessing/fill/fillFraction.csv" "$work/parallel/postProcessing/fill/fillFraction.csv" \
    || fail "serial and parallel fill curves"
echo "PASSED"
