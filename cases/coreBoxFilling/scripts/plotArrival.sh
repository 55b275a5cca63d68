#!/bin/bash
# Pictures of where and when the box filled (gnuplot; run after scripts/fillReport.sh):
#   postProcessing/fill/sandArrival.png   the sand arrival time of every box cell (the
#                                         3D box: its slice through the shooting hole),
#                                         grey: never reached (alpha < 0.5 at every write)
#   postProcessing/fill/ventFlows.png     the air flow out of each vent over time
# Usage: scripts/plotArrival.sh [caseDir]
set -e
case=${1:-${0%/*}/..}
cd "$case" || exit 1
command -v gnuplot > /dev/null || { echo "plotArrival: gnuplot not found (apt-get install gnuplot-nox)" >&2; exit 1; }
. system/geometrySummary
out=postProcessing/fill
[ -f $out/sandArrival.csv ] || { echo "plotArrival: no $out/sandArrival.csv (run scripts/fillReport.sh)" >&2; exit 1; }
rule=$(sed -n 's|^ *#include *"flowRules/\([^"]*\)".*|\1|p' constant/transportProperties)
awk -F, -v zs="${sliceZ:-}" -v h=$cellSizeMM 'NR > 1 && (zs == "" || ($3 - zs < h / 2 && zs - $3 <= h / 2)) { print $1, $2, $5 }' \
    $out/sandArrival.csv > $out/.arrival.dat
tmax=$(awk '$3 > m { m = $3 } END { print (m > 0 ? m : 1) }' $out/.arrival.dat)
half=$(awk -v h=$cellSizeMM 'BEGIN { print h / 2 }')
where="box"; [ -n "${sliceZ:-}" ] && where="slice z = $sliceZ mm"
gnuplot <<PLOT
set terminal pngcairo size 640,360 noenhanced
set output "$out/sandArrival.png"
set title "sand arrival time (alpha >= 0.5), $where, $rule"
set xlabel "x [mm]"; set ylabel "y [mm]"; set cblabel "arrival [s]"
set size ratio -1; set xrange [-2:$boxX1 + 2]; set yrange [-2:$boxY1 + 2]
set palette defined (0 '#2b83ba', 0.5 '#ffffbf', 1 '#d7191c'); set cbrange [0:$tmax]
set object 1 rect from $boxX0,$boxY0 to $boxX1,$boxY1 front fs empty border lc rgb 'black' lw 2
plot "$out/.arrival.dat" using 1:2:($half*1.04):($half*1.04):(\$3 >= 0 ? \$3 : 1/0) with boxxyerror fs solid 1.0 noborder lc palette notitle, \
     "" using (\$3 < 0 ? \$1 : 1/0):2:($half*1.04):($half*1.04) with boxxyerror fs solid 1.0 noborder lc rgb 'gray60' title "never"
PLOT
gnuplot <<PLOT
set terminal pngcairo size 800,450 noenhanced
set datafile separator ","
set output "$out/ventFlows.png"
set title "air out of each vent, $rule"
set xlabel "time [s]"; set ylabel "air flow [m^3/s]"; set key right top; set grid
plot for [k=1:$nVents] "$out/ventFlows.csv" every ::1 using 1:(column(2*k)) with lines title sprintf("vent%d", k)
PLOT
rm -f $out/.arrival.dat
echo "pictures: $out/sandArrival.png, $out/ventFlows.png"
