#!/bin/bash
# The studies of docs/core-box-filling.md, each a few runs of this case in copies
# under WORK_DIR, kept with scripts/keepResults.sh in results/<study>-<variant>/,
# compared in docs/images/coreBox-<study>-{fill,snapshots}.png:
#   vents   three vent layouts at the default shot (2 mm cells, 0.5 s): the default
#           (top corners, beside the nozzle, behind the core print), the corners
#           only, and the default layout with a tenth of the open area (f = 0.02)
#   rules   the rheometer's power law and the Newtonian fluid on the default shot
#           (2 mm cells, 0.5 s), beside the chain's carried rule of the vents
#           study's default run (run vents first: the same case)
#   3d      the 3D box, coarse (4 mm), on 2 ranks
# Usage: scripts/runStudy.sh vents|rules|3d WORK_DIR   (two runs at a time at most)
set -e
study=$1; work=$2
here=$(cd "${0%/*}/.." && pwd)
root=$(cd "$here/../.." && pwd)
export WETGRAN_SOURCE_DIR=${WETGRAN_SOURCE_DIR:-$root}
opts2d="-cellSize 2 -endTime 0.5"
case "$study" in
    vents) variants=("default||$opts2d"
                     "corners|s/^ventsTop=.*/ventsTop=\"4 96\"/;s/^ventsBottom=.*/ventsBottom=\"6 94\"/;s/^ventsRight=.*/ventsRight=\"\"/|$opts2d"
                     "smallArea|s/^ventOpenArea=.*/ventOpenArea=0.02/|$opts2d") ;;
    rules) variants=("powerLaw||$opts2d -flowRule powerLaw-F35-resin1-4kPa"
                     "newtonian||$opts2d -flowRule newtonian") ;;
    3d)    variants=("coarse||-3d -parallel") ;;
    *) echo "runStudy: study vents, rules or 3d, not '$study'" >&2; exit 1 ;;
esac
mkdir -p "$work"
run1() {
    local name=${1%%|*} rest=${1#*|}; local edit=${rest%%|*} opts=${rest#*|}
    local dir=$work/$study-$name
    rm -rf "$dir" && cp -r "$here" "$dir" && (cd "$dir" && ./Allclean && rm -rf results)
    [ -n "$edit" ] && sed -i "$edit" "$dir/caseParameters"
    local start=$(date +%s)
    (cd "$dir" && nice -n 10 ./Allrun $opts > Allrun.log 2>&1) || { echo "runStudy: $dir failed, see $dir/Allrun.log" >&2; return 1; }
    echo "$study-$name: $(( $(date +%s) - start )) s wall"
    "$here/scripts/keepResults.sh" "$dir" "$study-$name" "$opts"
}
# two at a time
pids=()
for v in "${variants[@]}"; do
    run1 "$v" & pids+=($!)
    if [ ${#pids[@]} -ge 2 ]; then wait ${pids[0]} || exit 1; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait $p || exit 1; done
# side by side, from the finished runs (their pictures' tables)
if [ "$study" != 3d ]; then
    args=(); times="0.1 0.2 0.3 0.4 0.5"
    if [ "$study" = rules ]; then
        [ -d "$work/vents-default" ] || { echo "runStudy: rules compares with $work/vents-default: run the vents study first" >&2; exit 1; }
        args+=("$work/vents-default:carried")
    fi
    for v in "${variants[@]}"; do n=${v%%|*}; args+=("$work/$study-$n:$n"); done
    "$here/scripts/compareFlowRules.sh" "$root/docs/images/coreBox-$study" "$times" "${args[@]}"
fi
