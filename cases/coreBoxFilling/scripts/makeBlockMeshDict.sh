#!/bin/bash
# Write system/blockMeshDict for the core box from the parameters in the
# environment (Allrun exports them after reading caseParameters and its options;
# run alone, this script reads ./caseParameters itself).
#
# The box is cut into a structured grid of blocks at every edge of the nozzle,
# the obstacle and the vents; blocks inside the obstacle are left out, the
# nozzle's blocks sit on top of the box and the sand reservoir's (if any) on top
# of the nozzle. All edges are snapped to the cellSize grid, so every cell is a
# cellSize square and the mesh is uniform.
# Patches: inlet (the blow head: top of the reservoir, or of the nozzle without
# one), vent1..ventN (one per vent, numbered bottom, top, left, right in the order
# given), walls, frontAndBack (empty).
# Cell zones: box (the cavity whose fill fraction is reported), nozzle, reservoir.
set -e
cd "${0%/*}/.." || exit 1
[ -n "$boxWidth" ] || . ./caseParameters

awk -v L="$boxWidth" -v H="$boxHeight" \
    -v xc="$nozzleCentre" -v wn="$nozzleWidth" -v hn="$nozzleLength" \
    -v wr="$reservoirWidth" -v hr="$reservoirHeight" \
    -v obst="$obstacle" -v wv="$ventWidth" \
    -v vB="$ventsBottom" -v vT="$ventsTop" -v vL="$ventsLeft" -v vR="$ventsRight" \
    -v h="$cellSize" '
function die(msg) { print "makeBlockMeshDict: " msg > "/dev/stderr"; err = 1; exit 1 }
# grid index of a length (mm), snapped to the cell size
function gi(x) { return int(x/h + 0.5 + 1e-9) }
function addX(i) { xs[i] = 1 }
function addY(j) { ys[j] = 1 }
function sortKeys(arr, out,    n, k, i, j, t) {
    n = 0; for (k in arr) out[++n] = k + 0
    for (i = 2; i <= n; i++) { t = out[i]; for (j = i - 1; j >= 1 && out[j] > t; j--) out[j+1] = out[j]; out[j+1] = t }
    return n
}
function inside(a, b, lo, hi) { return a >= lo && b <= hi }
BEGIN {
    if (h <= 0) die("cellSize must be positive")
    NX = gi(L); NY = gi(H); NH = gi(hn); NR = gi(hr + 0)
    if (NX < 4 || NY < 4) die("box of " L " x " H " mm too small for cellSize " h " mm")
    addX(0); addX(NX); addY(0); addY(NY); addY(NY + NH); addY(NY + NH + NR)
    n0 = gi(xc - wn/2); n1 = gi(xc + wn/2)
    if (n0 < 0 || n1 > NX || n1 <= n0) die("nozzle (centre " xc ", width " wn ") not on the top wall")
    if (NH < 1) die("nozzleLength must be at least one cell")
    addX(n0); addX(n1)
    r0 = n0; r1 = n1
    if (NR > 0) {
        r0 = gi(xc - wr/2); r1 = gi(xc + wr/2)
        if (r0 < 0 || r1 > NX || r0 > n0 || r1 < n1)
            die("reservoir (width " wr ") must span the nozzle and stay within the box width 0.." L " mm")
        addX(r0); addX(r1)
    }
    hasObst = split(obst, o, " ")
    if (hasObst) {
        if (hasObst != 4) die("obstacle must be \"x0 x1 y0 y1\", got \"" obst "\"")
        ox0 = gi(o[1]); ox1 = gi(o[2]); oy0 = gi(o[3]); oy1 = gi(o[4])
        if (ox0 < 0 || ox1 > NX || oy0 < 0 || oy1 > NY || ox1 <= ox0 || oy1 <= oy0)
            die("obstacle " obst " is not inside the box")
        if (oy1 == NY && ox0 < n1 && ox1 > n0) die("obstacle blocks the nozzle")
        addX(ox0); addX(ox1); addY(oy0); addY(oy1)
    }
    nv = 0
    nB = split(vB, b, " "); for (k = 1; k <= nB; k++) { nv++; vside[nv] = "bottom"; vpos[nv] = b[k] }
    nT = split(vT, t, " "); for (k = 1; k <= nT; k++) { nv++; vside[nv] = "top";    vpos[nv] = t[k] }
    nL = split(vL, l, " "); for (k = 1; k <= nL; k++) { nv++; vside[nv] = "left";   vpos[nv] = l[k] }
    nR = split(vR, r, " "); for (k = 1; k <= nR; k++) { nv++; vside[nv] = "right";  vpos[nv] = r[k] }
    if (nv == 0) die("no vents: the air in the box could not leave it (incompressible)")
    for (k = 1; k <= nv; k++) {
        a = gi(vpos[k] - wv/2); c = gi(vpos[k] + wv/2)
        if (c <= a) c = a + 1
        va[k] = a; vb[k] = c
        if (vside[k] == "bottom" || vside[k] == "top") {
            if (a < 0 || c > NX) die("vent at x = " vpos[k] " mm is off the " vside[k] " wall")
            if (vside[k] == "top" && a < n1 && c > n0) die("top vent at x = " vpos[k] " mm overlaps the nozzle")
            addX(a); addX(c)
        } else {
            if (a < 0 || c > NY) die("vent at y = " vpos[k] " mm is off the " vside[k] " wall")
            addY(a); addY(c)
        }
    }
    nx = sortKeys(xs, X); ny = sortKeys(ys, Y)
    # blocks: (i, j) spans X[i]..X[i+1], Y[j]..Y[j+1]
    nb = 0; nvert = 0
    for (j = 1; j < ny; j++) for (i = 1; i < nx; i++) {
        x0 = X[i]; x1 = X[i+1]; y0 = Y[j]; y1 = Y[j+1]
        if (y0 >= NY + NH) { if (!(x0 >= r0 && x1 <= r1)) continue; zone = "reservoir" }
        else if (y0 >= NY) { if (!(x0 >= n0 && x1 <= n1)) continue; zone = "nozzle" }
        else {
            if (hasObst && x0 >= ox0 && x1 <= ox1 && y0 >= oy0 && y1 <= oy1) continue
            zone = "box"
        }
        blk[i, j] = ++nb; bi[nb] = i; bj[nb] = j; bz[nb] = zone
        for (dj = 0; dj <= 1; dj++) for (di = 0; di <= 1; di++)
            if (!((i+di, j+dj) in vid)) { vid[i+di, j+dj] = nvert; vxi[nvert] = i+di; vyj[nvert] = j+dj; nvert++ }
    }
    # classify boundary faces of every block
    for (k = 1; k <= nb; k++) {
        i = bi[k]; j = bj[k]; x0 = X[i]; x1 = X[i+1]; y0 = Y[j]; y1 = Y[j+1]
        # front-plane vertex ids (z = 0) and back-plane ids (+ nvert)
        p0 = vid[i, j]; p1 = vid[i+1, j]; p2 = vid[i+1, j+1]; p3 = vid[i, j+1]
        if (!((i, j-1) in blk)) face(p0 " " p1 " " p1+nvert " " p0+nvert, "y", y0, x0, x1)
        if (!((i, j+1) in blk)) face(p3 " " p3+nvert " " p2+nvert " " p2, "y", y1, x0, x1)
        if (!((i-1, j) in blk)) face(p0 " " p0+nvert " " p3+nvert " " p3, "x", x0, y0, y1)
        if (!((i+1, j) in blk)) face(p1 " " p2 " " p2+nvert " " p1+nvert, "x", x1, y0, y1)
    }
    emit()
}
# a boundary face normal to dir at coordinate c, spanning a..b
function face(f, dir, c, a, b,    k, patch) {
    patch = "walls"
    if (dir == "y" && c == NY + NH + NR) patch = "inlet"
    for (k = 1; k <= nv; k++) {
        if (vside[k] == "bottom" && dir == "y" && c == 0  && inside(a, b, va[k], vb[k])) patch = "vent" k
        if (vside[k] == "top"    && dir == "y" && c == NY && inside(a, b, va[k], vb[k])) patch = "vent" k
        if (vside[k] == "left"   && dir == "x" && c == 0  && inside(a, b, va[k], vb[k])) patch = "vent" k
        if (vside[k] == "right"  && dir == "x" && c == NX && inside(a, b, va[k], vb[k])) patch = "vent" k
    }
    faces[patch] = faces[patch] "        (" f ")\n"
}
function emit(    k, i, j, z, m) {
    out = "system/blockMeshDict"
    printf "/*--------------------------------*- C++ -*----------------------------------*\\\n" > out
    printf "  Generated by scripts/makeBlockMeshDict.sh from caseParameters: do not edit.\n" > out
    printf "\\*---------------------------------------------------------------------------*/\n" > out
    printf "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n    object      blockMeshDict;\n}\n\n" > out
    printf "// box %g x %g mm, nozzle x = %g..%g mm (length %g), cell %g mm\n", NX*h, NY*h, n0*h, n1*h, NH*h, h > out
    printf "scale 0.001;\n\nvertices\n(\n" > out
    for (z = 0; z <= 1; z++) for (k = 0; k < nvert; k++)
        printf "    (%.10g %.10g %.10g)\n", X[vxi[k]]*h, Y[vyj[k]]*h, (z - 0.5)*h > out
    printf ");\n\nblocks\n(\n" > out
    for (k = 1; k <= nb; k++) {
        i = bi[k]; j = bj[k]
        p0 = vid[i, j]; p1 = vid[i+1, j]; p2 = vid[i+1, j+1]; p3 = vid[i, j+1]
        printf "    hex (%d %d %d %d %d %d %d %d) %s (%d %d 1) simpleGrading (1 1 1)\n", \
            p0, p1, p2, p3, p0+nvert, p1+nvert, p2+nvert, p3+nvert, bz[k], X[i+1]-X[i], Y[j+1]-Y[j] > out
    }
    printf ");\n\nedges ();\n\nboundary\n(\n" > out
    printf "    inlet\n    {\n        type patch;\n        faces\n        (\n%s        );\n    }\n", faces["inlet"] > out
    for (k = 1; k <= nv; k++) {
        m = "vent" k
        if (!(m in faces)) die("vent " k " (" vside[k] " wall at " vpos[k] " mm) has no free wall face (obstacle or nozzle there?)")
        printf "    %s    // %s wall, %g..%g mm\n    {\n        type patch;\n        faces\n        (\n%s        );\n    }\n", m, vside[k], va[k]*h, vb[k]*h, faces[m] > out
    }
    printf "    walls\n    {\n        type wall;\n        faces\n        (\n%s        );\n    }\n", faces["walls"] > out
    printf "    frontAndBack\n    {\n        type empty;\n        faces\n        (\n" > out
    for (k = 1; k <= nb; k++) {
        i = bi[k]; j = bj[k]
        p0 = vid[i, j]; p1 = vid[i+1, j]; p2 = vid[i+1, j+1]; p3 = vid[i, j+1]
        printf "            (%d %d %d %d)\n            (%d %d %d %d)\n", p0, p3, p2, p1, p0+nvert, p1+nvert, p2+nvert, p3+nvert > out
    }
    printf "        );\n    }\n);\n\nmergePatchPairs ();\n" > out
    # summary for the user (and for the post-processing: cell size and box area)
    boxCells = 0
    for (k = 1; k <= nb; k++) if (bz[k] == "box") boxCells += (X[bi[k]+1]-X[bi[k]]) * (Y[bj[k]+1]-Y[bj[k]])
    printf "box %g x %g mm, nozzle %g..%g mm x %g mm, cell %g mm, %d blocks, %d box cells (%g mm^2)\n", \
        NX*h, NY*h, n0*h, n1*h, NH*h, h, nb, boxCells, boxCells*h*h
    if (NR > 0) printf "reservoir %g..%g mm x %g mm (%g mm^2)\n", r0*h, r1*h, NR*h, (r1-r0)*NR*h*h
    if (hasObst) printf "obstacle x %g..%g y %g..%g mm\n", ox0*h, ox1*h, oy0*h, oy1*h
    for (k = 1; k <= nv; k++) printf "vent%d: %s wall %g..%g mm\n", k, vside[k], va[k]*h, vb[k]*h
    ventMonitors()
    # shell-readable summary for the post-processing
    out = "system/geometrySummary"
    printf "# Generated by scripts/makeBlockMeshDict.sh: do not edit.\n" > out
    printf "cellSizeMM=%g\nboxCells=%d\nboxVolume=%.10g   # [m^3], 2D: one cell thick\nnVents=%d\n", h, boxCells, boxCells*(h*0.001)^3, nv > out
    printf "boxX0=0\nboxX1=%g\nboxY0=0\nboxY1=%g\nnozzleX0=%g\nnozzleX1=%g\nnozzleY1=%g\n", NX*h, NY*h, n0*h, n1*h, (NY+NH)*h > out
    printf "reservoirX0=%g\nreservoirX1=%g\nreservoirY1=%g\n", r0*h, r1*h, (NY+NH+NR)*h > out
    # sand in nozzle and reservoir at t = 0 of a pressure shot (Allrun: setFields) [m^3]
    printf "shotVolume=%.10g\n", ((n1-n0)*NH + (r1-r0)*NR)*(h*0.001)^3 > out
    if (hasObst) printf "obstacleMM=\"%g %g %g %g\"\n", ox0*h, ox1*h, oy0*h, oy1*h > out
    for (k = 1; k <= nv; k++) printf "vent%dMM=\"%s %g %g\"\n", k, vside[k], va[k]*h, vb[k]*h > out
}
# the probe points of system/ventMonitors (scripts/writeVentMonitors.sh): half a cell
# inside the box at each vent, in the nozzle and in the blow head [m]
function ventMonitors(    out, k, px, py) {
    out = "system/ventProbeLocations"
    printf "" > out
    for (k = 1; k <= nv; k++) {
        c = (va[k] + vb[k]) / 2
        if (vside[k] == "bottom") { px = c; py = 0.5 }
        if (vside[k] == "top")    { px = c; py = NY - 0.5 }
        if (vside[k] == "left")   { px = 0.5; py = c }
        if (vside[k] == "right")  { px = NX - 0.5; py = c }
        printf "(%.10g %.10g 0)    // vent%d\n", px*h*0.001, py*h*0.001, k > out
    }
    printf "(%.10g %.10g 0)    // nozzle inlet\n", (n0+n1)/2*h*0.001, (NY+NH-0.5)*h*0.001 > out
    printf "(%.10g %.10g 0)    // blow head (top of the reservoir)\n", (n0+n1)/2*h*0.001, (NY+NH+NR-0.5)*h*0.001 > out
}
END { if (err) exit 1 }
'
. system/geometrySummary
scripts/writeVentMonitors.sh "$nVents" scripts/makeBlockMeshDict.sh < system/ventProbeLocations
rm -f system/ventProbeLocations
