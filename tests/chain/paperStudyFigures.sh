#!/bin/bash
# Test: the paper study (workflow/paperStudy.smk, docs/paper-study.md; issue 13).
#   1. its figures and tables rebuild from the kept results (cases/paperStudy/results/) by
#      scripts/paperStudy/makeFigures.sh, and the table is the one docs/paper-study/ holds
#      (the committed numbers are the kept results' numbers);
#   2. the campaign's DAG from scratch: one simulate job per run, configurations that
#      wetgran-dem accepts;
#   3. bad input: a folder without the kept dry run is refused with its name.
#   paperStudyFigures.sh SOURCE_DIR BIN_DIR WORK_DIR
# Exit 77 (ctest SKIP_RETURN_CODE) without gnuplot or snakemake.
set -u
src=$1; bin=$2; work=$3
command -v gnuplot > /dev/null || { echo "SKIPPED: gnuplot not installed"; exit 77; }
command -v snakemake > /dev/null || { echo "SKIPPED: snakemake not installed"; exit 77; }
rm -rf "$work" && mkdir -p "$work"

"$src/scripts/paperStudy/makeFigures.sh" "$src/cases/paperStudy/results" "$work/docs" "$bin" > "$work/figures.log" 2>&1 \
    || { cat "$work/figures.log"; echo "FAILED: makeFigures.sh on the kept results"; exit 1; }
for f in fig08-tau-p-dry fig09-strain-rate-dry fig10-tau-p-wet fig11-eta-I fig12-eta-I fig13-shear-bands \
         fig13-Rc-W willett-simple-full checks-dry-band; do
    for ext in png svg; do
        [ -s "$work/docs/$f.$ext" ] || { cat "$work/figures.log"; echo "FAILED: no $f.$ext"; exit 1; }
    done
done
diff -u "$src/docs/paper-study/table.md" "$work/docs/table.md" \
    || { echo "FAILED: the table rebuilt from the kept results differs from docs/paper-study/table.md"; exit 1; }

study=(-s "$src/workflow/paperStudy.smk" --directory "$work" --cores 1
       --config runs="$work/runs" keep="$work/keep" docs="$work/dag-docs" bin="$bin")
snakemake "${study[@]}" -n > "$work/dryrun.log" 2>&1 \
    || { tail -30 "$work/dryrun.log"; echo "FAILED: the study's dry run"; exit 1; }
jobs=$(awk '$1 == "simulate" { print $2; exit }' "$work/dryrun.log")
[ "$jobs" = 10 ] || { echo "FAILED: $jobs simulate jobs in the DAG, expected 10"; exit 1; }
snakemake "${study[@]}" --until configure > "$work/configure.log" 2>&1 \
    || { tail -30 "$work/configure.log"; echo "FAILED: the study's configure rule"; exit 1; }
for t in "$work"/runs/*.toml; do
    "$bin/wetgran-dem" check "$t" > /dev/null || { cat "$t"; echo "FAILED: $t is not a valid configuration"; exit 1; }
done
grep -q 'law = "willett_full"' "$work/runs/wet-42nl-0deg-full.toml" \
    || { echo "FAILED: the full-Willett run does not use willett_full"; exit 1; }
grep -q 'seed = 2' "$work/runs/dry-seed2.toml" || { echo "FAILED: dry-seed2 has no seed 2"; exit 1; }

mkdir -p "$work/empty"
if "$src/scripts/paperStudy/makeFigures.sh" "$work/empty" "$work/docs-empty" "$bin" > "$work/empty.log" 2>&1 \
   || ! grep -q "$work/empty/dry" "$work/empty.log"; then
    cat "$work/empty.log"; echo "FAILED: a folder without the dry run was not refused by name"; exit 1
fi
echo "paper study: 9 figures (PNG, SVG) and the table rebuilt from the kept results; 10 runs in the DAG"
