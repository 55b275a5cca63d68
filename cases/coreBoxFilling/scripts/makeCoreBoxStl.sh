#!/bin/bash
# Make the 3D core box's STL, constant/triSurface/coreBox3D.stl, from the 3D
# parameters of caseParameters with OpenFOAM's own tools — it stands for the STL a
# user exports from CAD (set stl3D in caseParameters to use one instead):
#   blockMesh (a block grid of the bounding box, cut at every edge of the shape,
#   in stl/ beside the case) -> topoSet (the cells of the box, shooting hole and
#   sand reservoir, without the core print and the pin that makes the hole in the
#   core) -> subsetMesh -> surfaceMeshExtract (its boundary as STL; the solids are
#   the patches: inlet, the top of the reservoir, and walls).
# Usage: scripts/makeCoreBoxStl.sh   (run by Allrun -3d; needs OpenFOAM's tools)
set -e
cd "${0%/*}/.." || exit 1
[ -n "$box3D" ] || . ./caseParameters
work=stl3D.tmp
rm -rf $work && mkdir -p $work/system $work/constant
cat > $work/system/controlDict <<CONTROL
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application blockMesh; startFrom startTime; startTime 0; stopAt endTime; endTime 0; deltaT 1;
writeControl timeStep; writeInterval 1; writeFormat ascii; writePrecision 8; timeFormat general;
CONTROL
for d in fvSchemes fvSolution; do cp system/$d $work/system/; done
set -- $box3D; L=$1; H=$2; D=$3
set -- $nozzle3D; xc=$1; zc=$2; wn=$3; hn=$4
set -- $reservoir3D; wr=$1; dr=$2; hr=$3
set -- $corePrint3D; cx0=$1; cx1=$2; cy1=$3; cz0=$4; cz1=$5
set -- $pin3D; px0=$1; px1=$2; pz0=$3; pz1=$4
h=$stlGrid3D
awk -v L=$L -v H=$H -v D=$D -v xc=$xc -v zc=$zc -v wn=$wn -v hn=$hn -v wr=$wr -v dr=$dr -v hr=$hr -v h=$h '
function die(m) { print "makeCoreBoxStl: caseParameters: " m > "/dev/stderr"; exit 1 }
BEGIN {
    if (wr < wn || dr < wn) die("reservoir3D must be wider and deeper than the shooting hole")
    if (xc - wr/2 < 0 || xc + wr/2 > L || zc - dr/2 < 0 || zc + dr/2 > D) die("reservoir3D must lie over the box")
    n = 0
    printf "FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\nscale 0.001;\n" > "'$work'/system/blockMeshDict"
    printf "vertices ((0 0 0) (%g 0 0) (%g %g 0) (0 %g 0) (0 0 %g) (%g 0 %g) (%g %g %g) (0 %g %g));\n", L, L, H+hn+hr, H+hn+hr, D, L, D, L, H+hn+hr, D, H+hn+hr, D > "'$work'/system/blockMeshDict"
    printf "blocks (hex (0 1 2 3 4 5 6 7) (%d %d %d) simpleGrading (1 1 1));\n", L/h + 0.5, (H+hn+hr)/h + 0.5, D/h + 0.5 > "'$work'/system/blockMeshDict"
    printf "boundary ( inlet { type patch; faces ((3 7 6 2)); } walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (0 3 2 1) (4 5 6 7)); } );\n" > "'$work'/system/blockMeshDict"
}'
# the fluid: box minus core print minus pin, plus shooting hole and reservoir
m() { awk -v a="$1" 'BEGIN { printf "%.10g", a / 1000 }'; }
cat > $work/system/topoSetDict <<TOPO
FoamFile { version 2.0; format ascii; class dictionary; object topoSetDict; }
actions
(
    { name fluid; type cellSet; action new; source boxToCell; box ($(m 0) $(m 0) $(m 0)) ($(m $L) $(m $H) $(m $D)); }
    { name fluid; type cellSet; action subtract; source boxToCell; box ($(m $cx0) $(m 0) $(m $cz0)) ($(m $cx1) $(m $cy1) $(m $cz1)); }
    { name fluid; type cellSet; action subtract; source boxToCell; box ($(m $px0) $(m 0) $(m $pz0)) ($(m $px1) $(m $H) $(m $pz1)); }
    { name fluid; type cellSet; action add; source boxToCell; box ($(m $(awk -v a=$xc -v b=$wn 'BEGIN{print a-b/2}')) $(m $H) $(m $(awk -v a=$zc -v b=$wn 'BEGIN{print a-b/2}'))) ($(m $(awk -v a=$xc -v b=$wn 'BEGIN{print a+b/2}')) $(m $(awk -v a=$H -v b=$hn 'BEGIN{print a+b}')) $(m $(awk -v a=$zc -v b=$wn 'BEGIN{print a+b/2}'))); }
    { name fluid; type cellSet; action add; source boxToCell; box ($(m $(awk -v a=$xc -v b=$wr 'BEGIN{print a-b/2}')) $(m $(awk -v a=$H -v b=$hn 'BEGIN{print a+b}')) $(m $(awk -v a=$zc -v b=$dr 'BEGIN{print a-b/2}'))) ($(m $(awk -v a=$xc -v b=$wr 'BEGIN{print a+b/2}')) $(m $(awk -v a=$H -v b=$hn -v c=$hr 'BEGIN{print a+b+c}')) $(m $(awk -v a=$zc -v b=$dr 'BEGIN{print a+b/2}'))); }
);
TOPO
(cd $work && blockMesh > log.blockMesh 2>&1 && topoSet > log.topoSet 2>&1 \
   && subsetMesh fluid -patch walls -overwrite > log.subsetMesh 2>&1 \
   && surfaceMeshExtract -noFunctionObjects coreBox3D.stl > log.surfaceMeshExtract 2>&1) \
   || { echo "makeCoreBoxStl: an OpenFOAM tool failed, see $work/log.*" >&2; exit 1; }
mkdir -p constant/triSurface
mv $work/coreBox3D.stl constant/triSurface/coreBox3D.stl
rm -rf $work
echo "constant/triSurface/coreBox3D.stl: $(grep -c facet constant/triSurface/coreBox3D.stl) triangles, solids: $(grep '^solid' constant/triSurface/coreBox3D.stl | awk '{print $2}' | tr '\n' ' ')"
