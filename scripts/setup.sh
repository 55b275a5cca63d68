#!/usr/bin/env bash
# Installs what wetgran needs from Debian's packages, then configures and builds it.
# Idempotent: re-running installs only what is missing and rebuilds incrementally.
#
#   scripts/setup.sh [--openfoam] [--native] [--debug] [--build-dir DIR]
#
#   --openfoam   also install OpenFOAM v1912 and its headers (scripts/setup-openfoam.sh)
#                and build foam_solver/ and its tests
#   --native     tune for this CPU (-march=native); the default build runs on any x86-64
#   --debug      Debug instead of Release
#   --build-dir  build folder (default: build)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir="$root/build"
with_openfoam=0
native=OFF
build_type=Release

while [ $# -gt 0 ]; do
  case "$1" in
    --openfoam) with_openfoam=1 ;;
    --native) native=ON ;;
    --debug) build_type=Debug ;;
    --build-dir) build_dir=$(realpath -m "$2"); shift ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

# Install only the packages that are missing, so a re-run costs no network time.
mapfile -t wanted < <(grep -v '^\s*#' "$root/scripts/debian-packages.txt" | sed '/^\s*$/d')
missing=()
for pkg in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq \
    -o DPkg::Lock::Timeout=600 "${missing[@]}"
fi

cmake_args=(-DCMAKE_BUILD_TYPE="$build_type" -DWETGRAN_NATIVE="$native")
if [ "$with_openfoam" -eq 1 ]; then
  "$root/scripts/setup-openfoam.sh"
  cmake_args+=(-DWETGRAN_OPENFOAM=ON
               -DWETGRAN_OPENFOAM_HEADERS="$("$root/scripts/setup-openfoam.sh" --print-cache)/OpenFOAM")
fi

cmake -S "$root" -B "$build_dir" "${cmake_args[@]}"
cmake --build "$build_dir" -j"$(nproc)"
echo "setup.sh: built in $build_dir"
