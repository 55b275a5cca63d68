#!/bin/bash
# Side-by-side pictures of finished coreBoxFilling runs (one per flow rule):
#   scripts/compareFlowRules.sh OUT_PREFIX "t1 t2 ..." CASE1[:LABEL1] CASE2[:LABEL2] ...
# writes OUT_PREFIX-snapshots.png (one row per case, one column per time, the
# sand fraction) and OUT_PREFIX-fill.png (the fill curves and vent losses together).
# Used by scripts/runStudy.sh for the vent study and the flow rules side by side.
# LABEL defaults to the case's flow-rule name. Each case must have been
# post-processed (Allrun does it: postProcessing/fill/ with the .alpha_<time>.dat
# tables of scripts/plotPhaseFraction.sh).
set -e
prefix=$1; times=$2; shift 2
[ $# -ge 1 ] || { echo "usage: $0 OUT_PREFIX \"t1 t2 ...\" CASE[:LABEL]..." >&2; exit 1; }
nrow=$#; ncol=$(echo $times | wc -w)
ruleOf() { sed -n 's|^ *#include *"flowRules/\([^"]*\)".*|\1|p' "$1/constant/transportProperties"; }
first=${1%%:*}
. $first/system/geometrySummary
half=$(awk -v h=$cellSizeMM 'BEGIN { print h / 2 * 1.04 }')
{
    echo "set terminal pngcairo size $((260 * ncol + 40)),$((175 * nrow + 50)) noenhanced font ',10'"
    echo "set output '$prefix-snapshots.png'"
    echo "load '$first/postProcessing/fill/.decorations.gp'"
    echo "unset colorbox; unset xtics; unset ytics; unset border"
    echo "set multiplot layout $nrow,$ncol margins 0.05,0.99,0.01,0.93 spacing 0.01,0.06"
    for arg in "$@"; do
        c=${arg%%:*}; label=${arg#*:}
        [ "$label" = "$arg" ] && label=$(ruleOf $c)
        j=0
        echo "load '$c/postProcessing/fill/.decorations.gp'; unset colorbox"   # its own vents
        for t in $times; do
            j=$((j + 1))
            f=$c/postProcessing/fill/.alpha_$t.dat
            [ -f $f ] || { echo "compareFlowRules: no $f (not a written time?)" >&2; exit 1; }
            if [ $j = 1 ]; then echo "set ylabel '$label' offset 1,0"; else echo "unset ylabel"; fi
            echo "set title 't = $t s'"
            echo "plot '$f' using 1:2:($half):($half):3 with boxxyerror fs solid 1.0 noborder lc palette notitle"
        done
    done
    echo "unset multiplot"
} | gnuplot
{
    echo "set terminal pngcairo size 800,500 noenhanced"
    echo "set output '$prefix-fill.png'"
    echo "set datafile separator ','"
    echo "set xlabel 'time [s]'; set ylabel 'fill fraction (solid), sand out of the vents / shot (dashed)'"
    echo "set yrange [0:1.05]; set key left top; set grid"
    printf "plot "
    i=0
    for arg in "$@"; do
        c=${arg%%:*}; label=${arg#*:}
        [ "$label" = "$arg" ] && label=$(ruleOf $c)
        i=$((i + 1))
        [ $i -gt 1 ] && printf ", "
        printf "'%s' every ::1 using 1:3 with lines lw 2 lc %d title '%s', '' every ::1 using 1:(\$4 > 0 ? \$5/\$4 : 0) with lines dt 2 lc %d notitle" \
            "$c/postProcessing/fill/fillFraction.csv" $i "$label" $i
    done
    echo
} | gnuplot
echo "wrote $prefix-snapshots.png, $prefix-fill.png"
