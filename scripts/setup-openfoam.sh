#!/usr/bin/env bash
# Installs OpenFOAM v1912 from Debian and builds the header cache foam_solver/ compiles against.
# Idempotent: a second run installs nothing and only refreshes the lnInclude links (seconds).
#
#   scripts/setup-openfoam.sh [--print-cache]
#
#   --print-cache   print the header cache folder and exit
#
# Debian ships the OpenFOAM binaries and libraries (openfoam, libopenfoam) but no headers.
# The headers come from the source package of the same version: a deb-src entry for
# bookworm main is added, `apt-get source --download-only openfoam` fetches the orig
# tarball, only the src/ folders foam_solver/ needs are unpacked, and OpenFOAM's own
# wmake/wmakeLnInclude makes their lnInclude folders. Nothing of it enters the repository:
# the cache is ${WETGRAN_OPENFOAM_CACHE:-/var/cache/wetgran/openfoam-1912}.
set -euo pipefail

cache=${WETGRAN_OPENFOAM_CACHE:-/var/cache/wetgran/openfoam-1912}
if [ "${1:-}" = "--print-cache" ]; then echo "$cache"; exit 0; fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
apt_install=(env DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq
             -o DPkg::Lock::Timeout=600)

# openfoam: solvers and utilities; libopenfoam: the libraries we link; openmpi-bin: mpirun
# for parallel runs; gnuplot-nox: the Couette case's flow-curve plot; bzip2: the orig
# tarball is .tar.bz2.
packages=(openfoam libopenfoam openmpi-bin gnuplot-nox bzip2 build-essential)
missing=()
for pkg in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
updated=0
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-openfoam.sh: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  updated=1
  "${apt_install[@]}" "${missing[@]}"
fi

version=$(dpkg-query -W -f='${Version}' openfoam)   # e.g. 1912.200626-1+b1
upstream=${version%%-*}                               # 1912.200626
case "$upstream" in
  1912.*) ;;
  *) echo "setup-openfoam.sh: installed openfoam is $version; wetgran's models are written for v1912" >&2
     exit 1 ;;
esac

stamp="$cache/.wetgran-source-$upstream"
src="$cache/OpenFOAM"
# The folders whose headers foam_solver/ includes (see foam_solver/CMakeLists.txt).
needed=(src/OpenFOAM src/OSspecific/POSIX src/finiteVolume src/meshTools
        src/transportModels/incompressible src/transportModels/twoPhaseMixture
        src/transportModels/interfaceProperties)

if [ ! -f "$stamp" ]; then
  # A deb-src stanza with the same URI and key as Debian's own main entry.
  srcs=/etc/apt/sources.list.d/wetgran-deb-src.sources
  if ! grep -rqs '^Types:.*deb-src' /etc/apt/sources.list.d/ && \
     ! grep -qs '^deb-src .*bookworm ' /etc/apt/sources.list; then
    echo "setup-openfoam.sh: adding $srcs"
    "${sudo_cmd[@]}" tee "$srcs" >/dev/null <<'EOF'
# Added by wetgran scripts/setup-openfoam.sh: OpenFOAM's headers come from its source package.
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
    updated=0   # the new source index is not fetched yet
  fi
  if [ "$updated" -eq 0 ]; then "${sudo_cmd[@]}" apt-get update -qq; fi

  "${sudo_cmd[@]}" mkdir -p "$cache"
  if [ "$(id -u)" -ne 0 ]; then "${sudo_cmd[@]}" chown "$(id -u):$(id -g)" "$cache"; fi
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  (cd "$tmp" && apt-get source --download-only -qq "openfoam=${version%+b*}" 2>/dev/null ||
                apt-get source --download-only -qq openfoam)
  tarballs=("$tmp"/openfoam_*.orig.tar.*)
  tarball=${tarballs[0]}
  [ -f "$tarball" ] || { echo "setup-openfoam.sh: apt-get source fetched no orig tarball" >&2; exit 1; }
  top=$(tar tjf "$tarball" | awk -F/ 'NR == 1 { print $1 }')
  echo "setup-openfoam.sh: unpacking wmake/ and ${needed[*]} of $(basename "$tarball")"
  rm -rf "$src" "$cache/$top"
  members=("$top/wmake" "$top/etc")
  for d in "${needed[@]}"; do members+=("$top/$d"); done
  tar xjf "$tarball" -C "$cache" "${members[@]}"
  mv "$cache/$top" "$src"
  touch "$stamp"
fi

# lnInclude: flat folders of links to every header of a library, as wmake builds them.
export WM_PROJECT_DIR="$src" WM_DIR="$src/wmake"
for d in "${needed[@]}"; do
  (cd "$src/$d" && "$WM_DIR/wmakeLnInclude" -u . >/dev/null 2>&1) ||
    { echo "setup-openfoam.sh: wmakeLnInclude failed in $src/$d (remove $cache to fetch it again)" >&2
      exit 1; }
done
echo "setup-openfoam.sh: OpenFOAM $version, headers in $src"
