#!/bin/bash
# The core box's solver with glibc's default malloc thresholds against the thresholds its
# Allrun sets (docs/performance.md, "malloc"), back to back in one invocation: interFoam's
# CPU time (ExecutionTime) and wall time (ClockTime) of each run, the saving, and whether
# the last written fields are the same (malloc must not change the arithmetic).
#
#   bench/foam/coreBoxMalloc.sh [--rounds N] [--work DIR] [-- ALLRUN_OPTIONS...]
#   bench/foam/coreBoxMalloc.sh --rounds 2 -- -cellSize 2 -endTime 0.3     # the chain's core box
#
# Each run is a fresh copy of cases/coreBoxFilling in WORK (default: a temporary folder,
# removed at the end); -noPictures is always added.
set -eu
src=$(cd "$(dirname "$0")/../.." && pwd)
rounds=1; work=""
while [ $# -gt 0 ]; do
    case "$1" in
        --rounds) rounds=$2; shift ;;
        --work) work=$2; shift ;;
        --) shift; break ;;
        -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
        *) echo "coreBoxMalloc.sh: unknown option $1 (try --help)" >&2; exit 1 ;;
    esac
    shift
done
case "$rounds" in ''|*[!0-9]*|0) echo "coreBoxMalloc.sh: --rounds $rounds: need a whole number >= 1" >&2; exit 1 ;; esac
if [ -z "$work" ]; then work=$(mktemp -d); trap 'rm -rf "$work"' EXIT; fi
mkdir -p "$work"
# interFoam's last "ExecutionTime = C s  ClockTime = W s" line: field NAME LOG
field() { grep -E "^ExecutionTime = " "$2" | tail -1 | sed -E "s/.*$1 = ([0-9.e+-]+) s.*/\1/"; }
echo "core box, Allrun $* -noPictures; $rounds round(s); $(nproc) CPUs, load $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-8s %-6s %12s %10s\n' round malloc "CPU [s]" "wall [s]"
declare -A cpu
for r in $(seq 1 "$rounds"); do
    for v in default tuned; do
        case=$work/$v-$r
        rm -rf "$case" && cp -r "$src/cases/coreBoxFilling" "$case" && rm -rf "$case/results"
        if [ "$v" = default ]; then
            env GLIBC_TUNABLES= WETGRAN_SOURCE_DIR="$src" "$case/Allrun" "$@" -noPictures > "$case/allrun.log" 2>&1
        else
            env -u GLIBC_TUNABLES WETGRAN_SOURCE_DIR="$src" "$case/Allrun" "$@" -noPictures > "$case/allrun.log" 2>&1
        fi || { tail -20 "$case/allrun.log"; echo "coreBoxMalloc.sh: Allrun failed in $case" >&2; exit 1; }
        c=$(field ExecutionTime "$case/log.interFoam"); w=$(field ClockTime "$case/log.interFoam")
        cpu[$v]="${cpu[$v]:-} $c"
        printf '%-8s %-6s %12s %10s\n' "$r" "$v" "$c" "$w"
    done
    t=$(cd "$work/default-$r" && ls -d [0-9]* | grep -E '^[0-9.e+-]+$' | sort -g | tail -1)
    if diff -r "$work/default-$r/$t" "$work/tuned-$r/$t" > /dev/null; then same="the same"; else same="DIFFERENT"; fi
    echo "round $r: fields at t = $t $same"
done
python3 - "${cpu[default]}" "${cpu[tuned]}" <<'PY'
import sys
d = [float(x) for x in sys.argv[1].split()]
t = [float(x) for x in sys.argv[2].split()]
md, mt = sum(d) / len(d), sum(t) / len(t)
print(f"mean CPU time: glibc's defaults {md:.2f} s, Allrun's thresholds {mt:.2f} s: {100 * (1 - mt / md):.1f} % saved")
PY
