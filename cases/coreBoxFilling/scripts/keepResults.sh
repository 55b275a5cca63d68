#!/bin/bash
# Keep the small results of a finished coreBoxFilling run (a study: the 3D box, the
# vent study, the flow rules side by side) in the repository, so that
# docs/core-box-filling.md is rebuilt from them in seconds:
#   results/NAME/summary.txt pockets.txt regions.txt   as the run wrote them
#   results/NAME/*.csv      fill curve, vent flows, vent pressures, thinned to at
#                           most 400 rows (the first, the last, evenly between)
#   results/NAME/*.png      fill curve, snapshots, arrival time, vent flows and pressures
#   results/NAME/run.txt    the command, the resolved parameters and the commit
# Usage: scripts/keepResults.sh RUN_DIR NAME "ALLRUN OPTIONS"
set -e
run=$1; name=$2; opts=$3
here=$(cd "${0%/*}/.." && pwd)
dest=$here/results/$name
src=$run/postProcessing/fill
[ -f $src/summary.txt ] || { echo "keepResults: no $src/summary.txt (run not finished?)" >&2; exit 1; }
# The commit the run was made from; "-dirty" only for changes outside the kept results
# and the studies' figures, which a study rewrites as it keeps each of its runs.
commitOfRun() {
    local c
    c=$(git -C "$here" rev-parse --short HEAD 2>/dev/null) || { echo unknown; return; }
    git -C "$here/../.." diff --quiet HEAD -- . ':(exclude)cases/coreBoxFilling/results' ':(exclude)docs/images' \
        2>/dev/null || c="$c-dirty"
    echo "$c"
}
rm -rf "$dest" && mkdir -p "$dest"
for f in summary.txt pockets.txt regions.txt; do [ -f $src/$f ] && cp $src/$f "$dest/"; done
for f in fillFraction.csv ventFlows.csv ventPressures.csv; do
    [ -f $src/$f ] || continue
    awk -v n=$(wc -l < $src/$f) 'NR == 1 || NR == n || (NR - 2) % int((n + 397) / 398) == 0' $src/$f > "$dest/$f"
done
for f in fillFraction.png alphaSnapshots.png sandArrival.png ventFlows.png ventPressures.png; do
    [ -f $src/$f ] && cp $src/$f "$dest/"
done
{
    echo "Allrun $opts"
    echo "commit $(commitOfRun)"
    echo "flow rule $(sed -n 's|^ *#include *"flowRules/\([^"]*\)".*|\1|p' $run/constant/transportProperties)"
    echo "interFoam $(grep -m1 '^Exec' $run/log.interFoam | sed 's/^Exec *: //'), $(grep 'ExecutionTime' $run/log.interFoam | tail -1)"
    echo "--- system/caseSettings"; grep -v '^libs' $run/system/caseSettings
    echo "--- caseParameters"; grep -v '^ *#' $run/caseParameters | grep -v '^$'
} > "$dest/run.txt"
echo "kept: $dest"
