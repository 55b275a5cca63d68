#!/bin/bash
# Test: the calibration campaign of F35 + sodium silicate (workflow/calibration.smk,
# cases/calibration/F35_sodium_silicate.yaml) as a dry run: 6 design points x 2 p_e
# levels = 12 DEM runs, their viscometers, the surrogate, the confirmation; the
# configurations it writes, which wetgran-dem must accept, carry the design's values and
# the surface tension that matches the target's Bond number. Runs no DEM.
#   calibrationDryRun.sh SOURCE_DIR BIN_DIR FOAM_LIBDIR WORK_DIR
# Exit 77 (ctest SKIP_RETURN_CODE) without snakemake or the wetgran OpenFOAM library
# (the campaign checks for it when it is read).
set -u
src=$1; bin=$2; lib=$3; work=$4
command -v snakemake > /dev/null || { echo "SKIPPED: snakemake not installed"; exit 77; }
[ -f "$lib/libwetgranViscosityModels.so" ] || { echo "SKIPPED: no $lib/libwetgranViscosityModels.so"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
flow=(-s "$src/workflow/calibration.smk" --directory "$work" --cores 1)
values=(preset="$src/cases/calibration/F35_sodium_silicate.yaml" out="$work/out" dem_bin="$bin" fit_bin="$bin" lib="$lib")
snakemake "${flow[@]}" -n --config "${values[@]}" > "$work/dryrun.log" 2>&1 \
    || { tail -30 "$work/dryrun.log"; echo "FAILED: the campaign's dry run"; exit 1; }
count() { awk -v r="$1" '$1 == r { print $2; exit }' "$work/dryrun.log"; }
# 12 design runs + 2 to confirm; 6 + 1 viscometer pairs
[ "$(count simulate)" = 14 ] || { echo "FAILED: $(count simulate) simulate jobs, expected 14"; exit 1; }
[ "$(count viscometer)" = 14 ] || { echo "FAILED: $(count viscometer) viscometer jobs, expected 14"; exit 1; }
corner=muc0.05-mur0.4-vb20-th30
targets=("$work/out/dem/$corner-pe8000.toml" "$work/out/dem/muc0.2-mur0.2-vb50-th15-pe4000.toml")
snakemake "${flow[@]}" "${targets[@]}" --config "${values[@]}" > "$work/configure.log" 2>&1 \
    || { tail -30 "$work/configure.log"; echo "FAILED: the campaign's configure rule"; exit 1; }
for t in "${targets[@]}"; do
    "$bin/wetgran-dem" check "$t" || { cat "$t"; echo "FAILED: $t is not a valid configuration"; exit 1; }
done
t=${targets[0]}
# gamma = F_c,target d_DEM / (pi d_target^2 cos theta) = pi 0.18e-3 0.072 cos 10 deg x 2e-3 /
# (pi (0.18e-3)^2 cos 30 deg) = 0.9098 N/m
if ! { grep -q '^friction_coefficient = 0.05$' "$t" && grep -q 'rolling_friction_coefficient = 0.4' "$t" &&
       grep -q 'bridge_volume_nl = 20' "$t" && grep -q 'contact_angle_deg = 30' "$t" &&
       grep -q 'pressure_kpa = 8.0' "$t" && grep -q 'surface_tension = 0.909' "$t"; }; then
    cat "$t"; echo "FAILED: the design's parameters are not in the configuration"; exit 1
fi
# the centre of mu_C's log-scale box 0.05-0.8 is the geometric mean 0.2, not the mean 0.425
grep -q '^friction_coefficient = 0.2$' "${targets[1]}" \
    || { cat "${targets[1]}"; echo "FAILED: the centre of the log-scale mu_C box is not 0.2"; exit 1; }
# The design on a log scale (cases/calibration/tiny.yaml: mu_C 0.01-0.16, log): its centre the
# geometric mean 0.04, the corners the box's ends; a bad scale is refused naming the key.
design=$(python3 "$src/workflow/calibration/design.py" "$src/cases/calibration/tiny.yaml") \
    || { echo "FAILED: design.py on tiny.yaml"; exit 1; }
echo "$design" | grep -q '^muc0.04-vb50,0,0,0.04,50$' && echo "$design" | grep -q '^muc0.16-vb80,1,1,0.16,80$' \
    || { echo "$design"; echo "FAILED: the log-scale design's points"; exit 1; }
sed 's/scale: log/scale: cubic/' "$src/cases/calibration/tiny.yaml" > "$work/badscale.yaml"
sed 's/low: 0.01, high: 0.16, scale: log/low: 0, high: 0.16, scale: log/' "$src/cases/calibration/tiny.yaml" > "$work/zerolow.yaml"
python3 "$src/workflow/calibration/design.py" "$work/badscale.yaml" > "$work/badscale.log" 2>&1
grep -q "factors.mu_c.scale = 'cubic'; allowed: linear, log" "$work/badscale.log" \
    || { cat "$work/badscale.log"; echo "FAILED: a bad scale was not refused by name"; exit 1; }
python3 "$src/workflow/calibration/design.py" "$work/zerolow.yaml" > "$work/zerolow.log" 2>&1
grep -q "factors.mu_c: scale log needs low > 0" "$work/zerolow.log" \
    || { cat "$work/zerolow.log"; echo "FAILED: a log scale with low = 0 was not refused"; exit 1; }
echo "calibration: 14 DEM runs in the DAG; 2 configurations checked by wetgran-dem; the log-scale design and its refusals"

