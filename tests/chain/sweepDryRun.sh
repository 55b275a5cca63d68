#!/bin/bash
# Test: the sweep campaign (workflow/sweep.smk) over V_b, theta and mu_C: its DAG as a
# dry run (one simulate job per combination, the dry run once per mu_C), and the
# configurations it writes, which wetgran-dem must accept. Runs no DEM.
#   sweepDryRun.sh SOURCE_DIR BIN_DIR WORK_DIR
# Exit 77 (ctest SKIP_RETURN_CODE) without snakemake.
set -u
src=$1; bin=$2; work=$3
command -v snakemake > /dev/null || { echo "SKIPPED: snakemake not installed"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
sweep=(-s "$src/workflow/sweep.smk" --directory "$work" --cores 1)
values=(vb_nl="[0, 42]" theta_deg="[0, 20]" mu_c="[0.01, 0.3]" runs="$work/runs" bin="$bin")
snakemake "${sweep[@]}" -n --config "${values[@]}" > "$work/dryrun.log" 2>&1 \
    || { tail -30 "$work/dryrun.log"; echo "FAILED: the sweep's dry run"; exit 1; }
jobs=$(awk '$1 == "simulate" { print $2; exit }' "$work/dryrun.log")
# 2 mu_C x (1 dry + 1 V_b x 2 theta) = 6 runs.
[ "$jobs" = 6 ] || { echo "FAILED: $jobs simulate jobs in the DAG, expected 6"; exit 1; }
names=(muc0.01-dry muc0.3-dry muc0.01-vb42nl-theta0deg muc0.3-vb42nl-theta20deg)
targets=()
for n in "${names[@]}"; do targets+=("$work/runs/$n.toml"); done
snakemake "${sweep[@]}" "${targets[@]}" --config "${values[@]}" > "$work/configure.log" 2>&1 \
    || { tail -30 "$work/configure.log"; echo "FAILED: the sweep's configure rule"; exit 1; }
for t in "${targets[@]}"; do
    "$bin/wetgran-dem" check "$t" || { cat "$t"; echo "FAILED: $t is not a valid configuration"; exit 1; }
done
if ! { grep -q 'friction_coefficient = 0.3' "$work/runs/muc0.3-vb42nl-theta20deg.toml" &&
       grep -q 'contact_angle_deg = 20' "$work/runs/muc0.3-vb42nl-theta20deg.toml" &&
       grep -q 'law = "none"' "$work/runs/muc0.01-dry.toml"; }; then
    echo "FAILED: the sweep's parameters are not in its configurations"; exit 1
fi
# The binaries are frozen in the run folder at the first start (workflow/rules/frozenBinaries.smk):
# a later build (a newer build/bin) must not replace them, or every finished run would rerun.
for b in wetgran-dem wetgran-fit; do
    [ -x "$work/runs/bin/$b" ] || { echo "FAILED: no frozen $work/runs/bin/$b"; exit 1; }
done
snakemake "${sweep[@]}" -n -p --config "${values[@]}" > "$work/commands.log" 2>&1
grep -q "$work/runs/bin/wetgran-dem run" "$work/commands.log" \
    || { echo "FAILED: the simulate jobs do not run the frozen binary"; exit 1; }
mkdir -p "$work/newbuild" && cp -p "$bin/wetgran-dem" "$bin/wetgran-fit" "$work/newbuild/"
frozen=$(stat -c %Y "$work/runs/bin/wetgran-dem")
touch -d '+1 minute' "$work/newbuild/wetgran-dem"
snakemake "${sweep[@]}" -n --config "${values[@]/#bin=*/bin=$work/newbuild}" > "$work/rebuilt.log" 2>&1 \
    || { tail -30 "$work/rebuilt.log"; echo "FAILED: the sweep's dry run after a rebuild"; exit 1; }
[ "$(stat -c %Y "$work/runs/bin/wetgran-dem")" = "$frozen" ] \
    || { echo "FAILED: a newer build replaced the campaign's frozen binary"; exit 1; }
[ -s "$work/runs/bin/version" ] || { echo "FAILED: no $work/runs/bin/version"; exit 1; }
echo "sweep: 6 runs in the DAG; the configurations of 4 checked by wetgran-dem; its binaries frozen in runs/bin"
