#!/usr/bin/env bash
# Builds and runs wetgran-bench (docs/performance.md), installing the Debian package
# `liggghts` first where it is missing, so that the benchmark can run LIGGGHTS on the
# same packing. Without LIGGGHTS (no package, no root) it still runs wetgran alone.
#
#   bench/run.sh [--native] [--build-dir DIR] [--no-install] [-- wetgran-bench options]
#
#   --native      build with WETGRAN_NATIVE=ON (-march=native); default: portable x86-64
#   --build-dir   build folder (default: build-bench-portable or build-bench-native)
#   --no-install  do not try to install liggghts
#   after --       passed on, e.g. -- --nrep 5 --reps 5 (see wetgran-bench --help)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
native=OFF
build_dir=""
install=1
while [ $# -gt 0 ]; do
  case "$1" in
    --native) native=ON ;;
    --build-dir) build_dir=$(realpath -m "$2"); shift ;;
    --no-install) install=0 ;;
    --) shift; break ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
if [ -z "$build_dir" ]; then
  if [ "$native" = ON ]; then build_dir="$root/build-bench-native"; else build_dir="$root/build-bench-portable"; fi
fi

if [ "$install" -eq 1 ] && ! command -v liggghts > /dev/null; then
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo -n); fi
  echo "run.sh: installing liggghts (Debian package) for the peer comparison"
  if ! DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq \
      -o DPkg::Lock::Timeout=600 liggghts openmpi-bin; then
    echo "run.sh: could not install liggghts; the benchmark runs wetgran alone" >&2
  fi
fi

mkdir -p "$build_dir"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DWETGRAN_NATIVE="$native" \
  -DWETGRAN_OPENFOAM=OFF -DWETGRAN_BUILD_TESTS=OFF > "$build_dir/configure.log" 2>&1 ||
  { cat "$build_dir/configure.log" >&2; exit 1; }
cmake --build "$build_dir" --target wetgran-bench -j"$(nproc)"
exec "$build_dir/bin/wetgran-bench" --work "$build_dir/bench-work" "$@"
