#!/bin/bash
# Test: the calibration campaign (workflow/calibration.smk) recovers known parameters
# from a flow curve the chain itself produced with them (cases/calibration/tiny.yaml:
# `truth`; tiny DEM runs, a coarse viscometer), within the uncertainty it reports
# (tests/chain/checkCalibration.py). Then a second invocation must find nothing to do.
#   calibrationTiny.sh SOURCE_DIR BUILD_BIN FOAM_LIBDIR WORK_DIR
# Exit 77 (ctest SKIP_RETURN_CODE) where snakemake, OpenFOAM, gnuplot or the wetgran
# OpenFOAM library are missing.
set -u
src=$1; bin=$2; lib=$3; work=$4
skip() { echo "SKIPPED: $*"; exit 77; }
for tool in snakemake simpleFoam blockMesh gnuplot; do
    command -v "$tool" > /dev/null || \
        skip "$tool not installed (scripts/debian-packages.txt, scripts/setup.sh --openfoam)"
done
[ -f "$lib/libwetgranViscosityModels.so" ] || skip "no $lib/libwetgranViscosityModels.so (build with -DWETGRAN_OPENFOAM=ON)"
if [ ! -x "$bin/wetgran-dem" ] || [ ! -x "$bin/wetgran-fit" ]; then echo "FAILED: no wetgran-dem/wetgran-fit in $bin"; exit 1; fi

preset=$src/cases/calibration/tiny.yaml
config=(preset="$preset" out="$work/out" dem_bin="$bin" fit_bin="$bin" lib="$lib")
rm -rf "$work" && mkdir -p "$work"
start=$(date +%s)
snakemake -s "$src/workflow/calibration.smk" --directory "$work" --cores 2 --config "${config[@]}" \
    > "$work/calibration.log" 2>&1
status=$?
echo "calibration on the tiny preset: $(( $(date +%s) - start )) s wall, exit status $status"
if [ "$status" -ne 0 ]; then
    tail -n 40 "$work/calibration.log"
    echo "FAILED: the campaign stopped (log: $work/calibration.log)"
    exit 1
fi
cat "$work/out/logs/confirmation.log"
python3 "$src/tests/chain/checkCalibration.py" "$preset" "$work/out" || exit 1
snakemake -s "$src/workflow/calibration.smk" --directory "$work" --cores 2 -n --config "${config[@]}" \
    > "$work/again.log" 2>&1
grep -q "Nothing to be done" "$work/again.log" || { cat "$work/again.log"; echo "FAILED: a second run would redo stages"; exit 1; }
echo "second invocation: nothing to be done"
