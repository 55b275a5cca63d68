#!/usr/bin/env bash
# Are two runs' results the same, bit for bit? Compares every dataset of RUN_A/fields.h5
# with RUN_B/fields.h5 exactly (every value to 17 digits; attributes such as the version,
# the run id and paths are not compared) and the CSV companions byte for byte. For
# changes that must not change results (a restructure, a faster kernel): run the same
# preset with the same thread count before and after, then
#   scripts/compare-runs.sh RUN_BEFORE RUN_AFTER      (exit 0: identical)
set -uo pipefail
[ $# -eq 2 ] || { sed -n '2,7p' "$0"; exit 2; }
a=$1 b=$2
for f in "$a/fields.h5" "$b/fields.h5"; do [ -f "$f" ] || { echo "compare-runs: no $f" >&2; exit 2; }; done
status=0
for f in cells.csv shearBands.csv; do
  [ -f "$a/$f" ] || continue
  if cmp -s "$a/$f" "$b/$f"; then echo "$f: identical"; else echo "$f: DIFFERS"; status=1; fi
done
n=0
for ds in $(h5ls -r "$a/fields.h5" | awk '$2 == "Dataset" {print $1}'); do
  n=$((n + 1))
  # The values alone (-A 0: no attributes), to 17 significant digits (exact for doubles).
  values() { h5dump -A 0 -m '%.17g' -y -w 0 -d "$ds" "$1" | sed -n '/DATA {/,/^ *}/p'; }
  if ! cmp -s <(values "$a/fields.h5") <(values "$b/fields.h5"); then echo "fields.h5 $ds: DIFFERS"; status=1; fi
done
[ $status -eq 0 ] && echo "fields.h5: all $n datasets identical" && echo IDENTICAL
exit $status
