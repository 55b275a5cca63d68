#!/bin/bash
# Pictures of the sand phase fraction alpha.sand at the written times:
#   postProcessing/fill/alpha_<time>.png       one per written time
#   postProcessing/fill/alphaSnapshots.png     up to 6 times side by side, the last included
#   postProcessing/fill/unfilled.txt           cells of the box still air (alpha < 0.5)
#                                              at the end: area and where they are
# How: the mesh is uniform squares (scripts/makeBlockMeshDict.sh), so every cell
# is drawn by gnuplot as a filled square at its centre (writeCellCentres) with
# the colour of its alpha; walls, obstacle, nozzle and vents are drawn on top.
# The 3D box (Allrun -3d) is drawn in its slice through the shooting hole's axis
# (the cells whose centre lies within half a cell of z = sliceZ; snappyHexMesh's
# cells are the background's cubes except at the walls, where they are snapped).
# Needs the case's time directories in ASCII (reconstructPar after a parallel run).
# Usage: scripts/plotPhaseFraction.sh [caseDir]
set -e
case=${1:-${0%/*}/..}
cd "$case" || exit 1
foamEnv=${WETGRAN_SOURCE_DIR:-../..}/cases/foamEnvironment.sh
[ -f "$foamEnv" ] || { echo "plotPhaseFraction: $foamEnv not found: set WETGRAN_SOURCE_DIR to the wetgran checkout" >&2; exit 1; }
. "$foamEnv"
command -v gnuplot > /dev/null || { echo "plotPhaseFraction: gnuplot not found (apt-get install gnuplot-nox)" >&2; exit 1; }
. system/geometrySummary
out=postProcessing/fill
mkdir -p $out
rule=$(sed -n 's|^ *#include *"flowRules/\([^"]*\)".*|\1|p' constant/transportProperties)

[ -f 0/C ] || postProcess -func writeCellCentres -time 0 > log.writeCellCentres 2>&1
times=$(ls -d [0-9]* | grep -E '^[0-9.e+-]+$' | sort -g | awk '$1 > 0')
[ -n "$times" ] || { echo "plotPhaseFraction: no time directories" >&2; exit 1; }

# the internal field of a volScalar/volVectorField file, one value (or "x y") per line
field() {
    awk '/^internalField/ {
            if ($2 == "uniform") { uni = $3; sub(";", "", uni); u = 1; next }
            getline; n = $1; getline; for (i = 0; i < n; i++) { getline; gsub(/[()]/, ""); print $1 (NF > 1 ? " " $2 " " $3 : "") }
            exit }
         END { if (u) print "uniform " uni }' "$1"
}
field 0/C > $out/.centres
ncell=$(wc -l < $out/.centres)

# the decorations common to every picture (mm)
deco=$out/.decorations.gp
{
    echo "set object 1 rect from $boxX0,$boxY0 to $boxX1,$boxY1 front fs empty border lc rgb 'black' lw 2"
    echo "set object 2 rect from $nozzleX0,$boxY1 to $nozzleX1,$nozzleY1 front fs empty border lc rgb 'black' lw 2"
    [ -n "$obstacleMM" ] && { set -- $obstacleMM; echo "set object 3 rect from $1,$3 to $2,$4 front fs solid 1.0 border lc rgb 'gray40' fc rgb 'gray70'"; }
    [ -n "${pinMM:-}" ] && { set -- $pinMM; echo "set object 4 rect from $1,$3 to $2,$4 front fs solid 1.0 border lc rgb 'gray40' fc rgb 'gray70'"; }
    for k in $(seq 1 $nVents); do
        eval set -- \$vent${k}MM
        case $1 in
            bottom) echo "set arrow from $2,0 to $3,0 nohead front lc rgb 'red' lw 5" ;;
            top)    echo "set arrow from $2,$boxY1 to $3,$boxY1 nohead front lc rgb 'red' lw 5" ;;
            left)   echo "set arrow from 0,$2 to 0,$3 nohead front lc rgb 'red' lw 5" ;;
            right)  echo "set arrow from $boxX1,$2 to $boxX1,$3 nohead front lc rgb 'red' lw 5" ;;
        esac
    done
    echo "set palette defined (0 'white', 0.5 '#d9b26f', 1 '#7a4a12')"
    echo "set cbrange [0:1]; set xrange [-2:$boxX1 + 2]; set yrange [-2:$nozzleY1 + 2]; set size ratio -1"
} > $deco

half=$(awk -v h=$cellSizeMM 'BEGIN { print h / 2 }')
for t in $times; do
    [ -f $t/alpha.sand ] || continue
    field $t/alpha.sand > $out/.alpha
    if head -1 $out/.alpha | grep -q uniform; then
        a=$(awk '{ print $2 }' $out/.alpha); awk -v a=$a -v zs="${sliceZ:-}" -v h=$cellSizeMM '
            zs == "" || ($3 * 1000 - zs < h / 2 && zs - $3 * 1000 <= h / 2) { print $1 * 1000, $2 * 1000, a }' $out/.centres > $out/.alpha_$t.dat
    else
        [ "$(wc -l < $out/.alpha)" = "$ncell" ] || { echo "plotPhaseFraction: $t/alpha.sand has not $ncell cells" >&2; exit 1; }
        paste -d' ' $out/.centres $out/.alpha | awk -v zs="${sliceZ:-}" -v h=$cellSizeMM '
            zs == "" || ($3 * 1000 - zs < h / 2 && zs - $3 * 1000 <= h / 2) { print $1 * 1000, $2 * 1000, $4 }' > $out/.alpha_$t.dat
    fi
    gnuplot <<PLOT
set terminal pngcairo size 640,440 noenhanced
set output "$out/alpha_$t.png"
load "$deco"
set title "alpha.sand at t = $t s ($rule)"
set xlabel "x [mm]"; set ylabel "y [mm]"; set cblabel "sand fraction"
plot "$out/.alpha_$t.dat" using 1:2:($half*1.04):($half*1.04):3 with boxxyerror fs solid 1.0 noborder lc palette notitle
PLOT
done

# up to 6 snapshots side by side, evenly spread, the last one included
sel=$(echo $times | tr ' ' '\n' | awk '{ t[NR] = $1 } END { n = NR; m = (n < 6) ? n : 6; for (i = 1; i <= m; i++) print t[int((i * n) / m + 0.5) < 1 ? 1 : int((i * n) / m + 0.5)] }' | uniq)
nsel=$(echo $sel | wc -w)
{
    echo "set terminal pngcairo size $((330 * nsel)),300 noenhanced"
    echo "set output '$out/alphaSnapshots.png'"
    echo "load '$deco'"
    echo "unset colorbox; unset xtics; unset ytics; set lmargin 1; set rmargin 1"
    echo "set multiplot layout 1,$nsel title 'alpha.sand, flow rule $rule'"
    for t in $sel; do
        echo "set title 't = $t s'"
        echo "plot '$out/.alpha_$t.dat' using 1:2:($half*1.04):($half*1.04):3 with boxxyerror fs solid 1.0 noborder lc palette notitle"
    done
    echo "unset multiplot"
} | gnuplot

# the unfilled regions at the end: box cells with alpha < 0.5
last=$(echo $times | tr ' ' '\n' | tail -1)
awk -v h=$cellSizeMM -v y1=$boxY1 -v xm=$(awk -v a=$boxX1 "BEGIN { print a / 2 }") -v t=$last '
    $2 < y1 && $3 < 0.5 { n++; sx += $1; sy += $2
        if (n == 1 || $1 < x0) x0 = $1; if (n == 1 || $1 > x1) x1 = $1
        if (n == 1 || $2 < ya) ya = $2; if (n == 1 || $2 > yb) yb = $2
        q = ($1 < xm ? "left" : "right") "-" ($2 < y1 / 2 ? "bottom" : "top"); c[q]++ }
    END {
        printf "unfilled at t = %s s (box cells with alpha < 0.5): %d cells, %.1f mm^2\n", t, n, n * h * h
        if (n) {
            printf "  centroid (%.1f, %.1f) mm, within x %.1f..%.1f, y %.1f..%.1f mm\n", sx / n, sy / n, x0 - h/2, x1 + h/2, ya - h/2, yb + h/2
            for (q in c) printf "  %-13s %6.1f mm^2\n", q, c[q] * h * h
        }
    }' $out/.alpha_$last.dat > $out/unfilled.txt
rm -f $out/.alpha $out/.centres
cat $out/unfilled.txt
echo "pictures: $out/alpha_*.png, $out/alphaSnapshots.png"
