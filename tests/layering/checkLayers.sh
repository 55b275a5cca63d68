#!/usr/bin/env bash
# The folders are the layers (docs/architecture.md, "Modules and layers"): a file may
# include project headers only from its own folder or from a layer below it. This
# check keeps it that way; it prints every include that reaches up and fails on any.
#   checkLayers.sh SOURCE_DIR
set -euo pipefail
root=${1:-$(dirname "$0")/../..}
cd "$root"
# Bottom to top. dem/config/parameters.hpp is plain data that every DEM layer reads.
layers=(common dem/core dem/geometry dem/interaction dem/config dem/neighbour dem/integration
        dem/engine dem/experiments dem/io dem/coarse_graining dem/app)
rank() {
  local path=$1 k
  for k in "${!layers[@]}"; do
    case "$path" in "${layers[$k]}"/*) echo "$k"; return ;; esac
  done
  echo -1
}
bad=0
for k in "${!layers[@]}"; do
  while IFS= read -r line; do
    file=${line%%:*}
    inc=$(sed -E 's/.*#include "([^"]+)".*/\1/' <<<"$line")
    [ "$inc" = dem/config/parameters.hpp ] && continue
    r=$(rank "$inc")
    if [ "$r" -gt "$k" ]; then echo "$file includes $inc (a higher layer)"; bad=1; fi
  done < <(grep -rn '#include "\(common\|dem\|rheology\)/' "${layers[$k]}" || true)
done
# rheology/ meets dem/ only through files: it may include common/ and itself.
if grep -rn '#include "dem/' rheology; then echo "rheology/ includes dem/ (see above)"; bad=1; fi
[ $bad -eq 0 ] && echo "layers: no include reaches up"
exit $bad
