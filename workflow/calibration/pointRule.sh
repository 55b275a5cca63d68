#!/bin/bash
# The dimensionless rule of one design point (workflow/calibration.smk, rule
# dimensionless): mu(I, Bo) = mu(I) + c* Bo over the point's runs at every p_e
# (wetgran-fit dimensionless, docs/rheology.md). A fitted c* < 0 (a short run's scatter
# where the bridges add little) would give a cohesion the muI model refuses (c >= 0),
# so the carry would stop the campaign: such a point is refitted with c* = 0
# (--fix-cohesion 0, the choice docs/rheology.md recommends over clamping), said in
# its log and in OUTDIR/cohesionFixed.txt.
#
#   pointRule.sh FIT OUTDIR 'OPTIONS' FIELDS.h5 ...
set -euo pipefail
fit=$1; out=$2; options=$3
shift 3
# shellcheck disable=SC2086
"$fit" dimensionless "$@" $options -o "$out"
rm -f "$out/cohesionFixed.txt"
cstar=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['rule']['parameters']['cStar']['value'])" \
        "$out/dimensionlessRule.json")
if python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 0 else 1)" "$cstar"; then
    echo "pointRule: cStar = $cstar < 0: refitted with cStar = 0 (--fix-cohesion 0)"
    # shellcheck disable=SC2086
    "$fit" dimensionless "$@" $options --fix-cohesion 0 -o "$out"
    echo "cStar fitted $cstar < 0; refitted with cStar = 0 (workflow/calibration/pointRule.sh)" > "$out/cohesionFixed.txt"
fi
