#!/usr/bin/env bash
# Prepare a fresh Debian bookworm machine and build build/lmp with the POLYHEDRON package.
# Idempotent: a second run installs nothing and rebuilds only what changed.
#   LAMMPS_SOURCE_DIR=/path/to/lammps tools/setup.sh   # use a LAMMPS tree you already have
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${POLYHEDRON_BUILD_DIR:-$repo/build}

debian_packages=(g++ cmake ninja-build ccache pkg-config dpkg-dev
  openmpi-bin libopenmpi-dev libeigen3-dev libqhull-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-numpy python3-scipy python3-matplotlib)

sudo_if_needed() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

install_missing_packages() {
  local missing=()
  for p in "${debian_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing Debian packages: ${missing[*]}"
  sudo_if_needed apt-get update -qq
  sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Debian's binary LAMMPS lacks the headers a package needs, so we take its source package.
enable_deb_src() {
  local src=/etc/apt/sources.list.d/debian-src.sources
  [ -f "$src" ] && return 0
  [ -f /etc/apt/sources.list.d/debian.sources ] || { echo "setup: no /etc/apt/sources.list.d/debian.sources to mirror" >&2; exit 1; }
  sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources | sudo_if_needed tee "$src" >/dev/null
  sudo_if_needed apt-get update -qq
}

fetch_lammps_source() {
  local deps=$repo/.deps
  local tree
  tree=$(ls -d "$deps"/lammps-*/ 2>/dev/null | head -n1 || true)
  if [ -z "$tree" ]; then
    enable_deb_src
    mkdir -p "$deps"
    echo "setup: fetching Debian's LAMMPS source package (29 Sep 2021 update 2)" >&2
    (cd "$deps" && apt-get source -qq --download-only lammps >/dev/null 2>&1 && dpkg-source -x --no-check ./lammps_*.dsc >/dev/null)
    rm -f "$deps"/lammps_*.tar.* "$deps"/lammps_*.dsc
    tree=$(ls -d "$deps"/lammps-*/ | head -n1)
  fi
  echo "${tree%/}"
}

install_missing_packages
lammps_src=${LAMMPS_SOURCE_DIR:-$(fetch_lammps_source)}
[ -f "$lammps_src/src/version.h" ] || { echo "setup: $lammps_src is not a LAMMPS source tree (no src/version.h)" >&2; exit 1; }

# paths relative to the clone let ccache reuse objects across clones (CI builds a fresh one)
export CCACHE_BASEDIR="$repo"
cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DLAMMPS_SOURCE_DIR="$lammps_src" -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build "$build" -j"$(nproc)"
