#!/bin/bash
# Where and when the box filled, from the written time directories of a
# coreBoxFilling run (2D or the 3D box, serial or reconstructed):
#   <last time>/sandArrival               volScalarField: the first written time at
#                                         which the cell held sand (alpha >= 0.5) [s],
#                                         -1 where it never did (ParaView, foamToVTK)
#   postProcessing/fill/sandArrival.csv   x, y, z [mm], V [mm^3], arrival [s] of the box cells
#   postProcessing/fill/regions.txt       the box cut into regions (3 x 2, x 2 in z
#                                         in 3D): when each region was 50, 90, 99 % sand
#   postProcessing/fill/pockets.txt       the unfilled pockets at the end: connected
#                                         sets of box cells with alpha < 0.5, each
#                                         with its volume, centroid and extent
# The arrival time is resolved to the write interval. Cells are joined into pockets
# through the faces of the lattice of the cell size (the 2D mesh is that lattice;
# snappyHexMesh's 3D mesh is its castellated cells, the cell centres stay in their
# lattice cells), so this needs no mesh connectivity from OpenFOAM.
# Usage: scripts/fillReport.sh [caseDir]
set -e
case=${1:-${0%/*}/..}
cd "$case" || exit 1
foamEnv=${WETGRAN_SOURCE_DIR:-../..}/cases/foamEnvironment.sh
[ -f "$foamEnv" ] || { echo "fillReport: $foamEnv not found: set WETGRAN_SOURCE_DIR to the wetgran checkout" >&2; exit 1; }
. "$foamEnv"
. system/geometrySummary
out=postProcessing/fill
mkdir -p $out

[ -f 0/C ] || postProcess -func writeCellCentres -time 0 > log.writeCellCentres 2>&1
[ -f 0/V ] || postProcess -func writeCellVolumes -time 0 > log.writeCellVolumes 2>&1
times=$(ls -d [0-9]* | grep -E '^[0-9.e+-]+$' | sort -g | awk '$1 > 0')
[ -n "$times" ] || { echo "fillReport: no time directories" >&2; exit 1; }
last=$(echo $times | tr ' ' '\n' | tail -1)

# the internal field of a volScalar/volVectorField file, one value (or "x y z") per line
field() {
    awk '/^internalField/ {
            if ($2 == "uniform") { uni = $3; sub(";", "", uni); u = 1; exit }
            getline; n = $1; getline; for (i = 0; i < n; i++) { getline; gsub(/[()]/, ""); print }
            exit }
         END { if (u) print "uniform " uni }' "$1"
}
field 0/C > $out/.C
field 0/V > $out/.V
ncell=$(wc -l < $out/.C)
# one column of alpha per written time
cols=""
for t in $times; do
    field $t/alpha.sand > $out/.a_$t
    if head -1 $out/.a_$t | grep -q uniform; then
        a=$(awk '{ print $2 }' $out/.a_$t); awk -v n=$ncell -v a=$a 'BEGIN { for (i = 0; i < n; i++) print a }' > $out/.a_$t
    fi
    [ "$(wc -l < $out/.a_$t)" = "$ncell" ] || { echo "fillReport: $t/alpha.sand has not $ncell cells" >&2; exit 1; }
    cols="$cols $out/.a_$t"
done

paste -d' ' $out/.C $out/.V $cols | awk -v times="$times" -v h=$cellSizeMM -v y1=$boxY1 \
    -v x0=$boxX0 -v x1=$boxX1 -v zdim="${boxZ1:-}" -v last=$last \
    -v csv=$out/sandArrival.csv -v fld=$out/.arrival -v reg=$out/regions.txt -v pk=$out/pockets.txt '
BEGIN { nt = split(times, T, " "); print "x_mm,y_mm,z_mm,V_mm3,arrival_s" > csv; is3D = (zdim != "") }
{
    n++; x = $1 * 1000; y = $2 * 1000; z = $3 * 1000; V = $4 * 1e9
    arr = -1
    for (k = 1; k <= nt; k++) if ($(4 + k) >= 0.5) { arr = T[k]; break }
    print arr > fld
    if (y >= y1) next                                   # nozzle, reservoir: not the box
    printf "%.4f,%.4f,%.4f,%.6g,%s\n", x, y, z, V, arr > csv
    # regions: thirds in x, halves in y (and in z in 3D)
    rx = int(3 * (x - x0) / (x1 - x0)); if (rx > 2) rx = 2; if (rx < 0) rx = 0
    ry = (y < y1 / 2) ? 0 : 1
    rz = is3D ? ((z < zdim / 2) ? 0 : 1) : 0
    r = rx " " ry " " rz; Vr[r] += V
    for (k = 1; k <= nt; k++) if ($(4 + k) >= 0.5) sandV[r, k] += V
    # pockets at the end: lattice index of the air cells of the box
    if ($(4 + nt) < 0.5) {
        key = int(x / h) " " int(y / h) " " (is3D ? int(z / h) : 0)
        air[key] = 1; ax[key] = x; ay[key] = y; az[key] = z; aV[key] = V
    }
}
END {
    # regions: the first written times at which 50, 90 and 99 % of its volume is sand
    print "region (x third, y half" (is3D ? ", z half" : "") "), its size, and when 50 / 90 / 99 % of it was sand [s]:" > reg
    for (r in Vr) {
        split(r, q, " "); line = ""
        for (g = 1; g <= 3; g++) {
            goal = (g == 1 ? 0.5 : g == 2 ? 0.9 : 0.99); tf = "-"
            for (k = 1; k <= nt; k++) if (sandV[r, k] >= goal * Vr[r]) { tf = T[k]; break }
            line = line sprintf(" %8s", tf)
        }
        printf "  x %s, y %s%s %8.1f %s %s\n", (q[1] == 0 ? "left  " : q[1] == 1 ? "middle" : "right "), (q[2] ? "top   " : "bottom"), (is3D ? (q[3] ? ", z back " : ", z front") : ""), Vr[r] / (is3D ? 1 : h), (is3D ? "mm^3" : "mm^2"), line > reg
    }
    # pockets: flood fill over the lattice faces
    np = 0
    for (c in air) if (!(c in id)) {
        np++; head = 1; tail = 1; stack[1] = c; id[c] = np
        while (head <= tail) {
            cur = stack[head++]; split(cur, p, " ")
            pV[np] += aV[cur]; px[np] += aV[cur] * ax[cur]; py[np] += aV[cur] * ay[cur]; pz[np] += aV[cur] * az[cur]
            if (!(np in lox) || ax[cur] < lox[np]) lox[np] = ax[cur]; if (!(np in hix) || ax[cur] > hix[np]) hix[np] = ax[cur]
            if (!(np in loy) || ay[cur] < loy[np]) loy[np] = ay[cur]; if (!(np in hiy) || ay[cur] > hiy[np]) hiy[np] = ay[cur]
            if (!(np in loz) || az[cur] < loz[np]) loz[np] = az[cur]; if (!(np in hiz) || az[cur] > hiz[np]) hiz[np] = az[cur]
            for (d = 1; d <= 6; d++) {
                i = p[1] + (d == 1) - (d == 2); j = p[2] + (d == 3) - (d == 4); kk = p[3] + (d == 5) - (d == 6)
                nb = i " " j " " kk
                if ((nb in air) && !(nb in id)) { id[nb] = np; stack[++tail] = nb }
            }
        }
    }
    total = 0; for (k = 1; k <= np; k++) total += pV[k]
    unit = is3D ? "mm^3" : "mm^2 (x the cell thickness)"
    printf "unfilled pockets at t = %s s (connected box cells with alpha < 0.5): %d, %.1f %s in all\n", last, np, total / (is3D ? 1 : h), unit > pk
    # largest first
    for (k = 1; k <= np; k++) order[k] = k
    for (a = 2; a <= np; a++) { v = order[a]; for (b = a - 1; b >= 1 && pV[order[b]] < pV[v]; b--) order[b + 1] = order[b]; order[b + 1] = v }
    for (a = 1; a <= np && a <= 20; a++) {
        k = order[a]
        printf "  pocket %d: %.1f %s, centroid (%.1f, %.1f%s) mm, x %.1f..%.1f, y %.1f..%.1f%s mm\n", a, pV[k] / (is3D ? 1 : h), (is3D ? "mm^3" : "mm^2"), \
            px[k] / pV[k], py[k] / pV[k], (is3D ? sprintf(", %.1f", pz[k] / pV[k]) : ""), lox[k] - h / 2, hix[k] + h / 2, loy[k] - h / 2, hiy[k] + h / 2, \
            (is3D ? sprintf(", z %.1f..%.1f", loz[k] - h / 2, hiz[k] + h / 2) : "") > pk
    }
    if (np > 20) printf "  (%d smaller pockets not listed)\n", np - 20 > pk
}'

# the arrival time as an OpenFOAM field in the last time directory
{
    cat <<HEAD
FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    location    "$last";
    object      sandArrival;
}
// Written by scripts/fillReport.sh: the first written time with alpha.sand >= 0.5 [s], -1: never

dimensions      [0 0 1 0 0 0 0];

internalField   nonuniform List<scalar>
$ncell
(
HEAD
    cat $out/.arrival
    cat <<TAIL
)
;

boundaryField
{
    #includeEtc "caseDicts/setConstraintTypes"
    ".*"
    {
        type            zeroGradient;
    }
}
TAIL
} > $last/sandArrival
rm -f $out/.C $out/.V $out/.a_* $out/.arrival
cat $out/regions.txt $out/pockets.txt
