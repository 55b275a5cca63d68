#!/bin/sh
# The figures and the tables of the paper study (docs/paper-study.md) from its kept results
# only, in seconds:
#   scripts/paperStudy/makeFigures.sh [KEEP [DOCS [BIN]]]
# KEEP: the kept results (default cases/paperStudy/results), DOCS: where the PNG/SVG
# figures and table.md go (default docs/paper-study), BIN: the folder of wetgran-fit
# (default build/bin), which fits eta ~ I^-alpha piecewise (one break) to each run's cells.
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
KEEP=${1:-$ROOT/cases/paperStudy/results}
DOCS=${2:-$ROOT/docs/paper-study}
BIN=${3:-$ROOT/build/bin}
[ -d "$KEEP/dry" ] || { echo "makeFigures.sh: $KEEP/dry: no kept dry run (run workflow/paperStudy.smk first)" >&2; exit 1; }
mkdir -p "$DOCS"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/paperStudy.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
for run in "$KEEP"/*/; do
  name=$(basename "$run")
  [ -f "$run/cells.csv" ] || continue
  # The regimes of eta(I): the paper's alpha from 0.9 to 2 (section 4.3.2).
  "$BIN/wetgran-fit" piecewise "$run/cells.csv" -o "$WORK/$name-viscosity" --breaks 1 \
    --min-strain-rate-fraction 0.1 > "$WORK/$name-viscosity.log" 2>&1 ||
    echo "makeFigures.sh: $name: the piecewise eta(I) fit was refused, see below" >&2
done
python3 "$ROOT/scripts/paperStudy/paperStudy.py" "$KEEP" "$WORK" > "$WORK/table.md"
gnuplot -e "work='$WORK'; keep='$KEEP'; out='$DOCS'" "$ROOT/scripts/paperStudy/figures.gp"
# The table last, atomically: a failed figure leaves the previous table in place.
mv "$WORK/table.md" "$DOCS/table.md.tmp" && mv "$DOCS/table.md.tmp" "$DOCS/table.md"
echo "paper study: $(ls "$DOCS" | grep -c '\.png$') figures and table.md in $DOCS"
