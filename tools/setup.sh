#!/usr/bin/env bash
# Prepare a fresh Debian bookworm machine and build build/lmp (and liblammps.so) with the POLYHEDRON
# package, against LAMMPS 4 Feb 2025 (the version Debian trixie ships).
# Idempotent: a second run installs nothing and rebuilds only what changed.
#   LAMMPS_SOURCE_DIR=/path/to/lammps tools/setup.sh   # use a LAMMPS tree you already have
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${POLYHEDRON_BUILD_DIR:-$repo/build}

# the one place that names the LAMMPS version: Debian trixie's source package
lammps_debian_version=20250204+dfsg.1-2
lammps_tree_name=lammps-4Feb2025

# libopenblas0-serial: an optimized single-threaded BLAS, which Debian's alternatives then give to
# CHOLMOD in place of the reference BLAS (3.1x on an N = 100 relaxation; threads would compete with
# the MPI ranks for the cores)
debian_packages=(g++ cmake ninja-build ccache pkg-config dpkg-dev xz-utils patch
  openmpi-bin libopenmpi-dev libeigen3-dev libsuitesparse-dev libopenblas0-serial libqhull-dev libyaml-dev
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

# Debian's binary LAMMPS lacks the headers a package needs, so we take trixie's source package:
# a deb-src entry for trixie beside bookworm's own entries (same mirror and keyring).
enable_trixie_sources() {
  local src=/etc/apt/sources.list.d/polyhedron-trixie-src.sources
  [ -f "$src" ] || {
    [ -f /etc/apt/sources.list.d/debian.sources ] || { echo "setup: no /etc/apt/sources.list.d/debian.sources to mirror" >&2; exit 1; }
    awk '/^URIs:/ && !done {print "Types: deb-src"; print; print "Suites: trixie"; print "Components: main";
         print "Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg"; done=1}' \
      /etc/apt/sources.list.d/debian.sources | sudo_if_needed tee "$src" >/dev/null
  }
  apt-cache showsrc lammps 2>/dev/null | grep -q "^Version: $lammps_debian_version$" || sudo_if_needed apt-get update -qq
}

# The registry serves the orig and Debian tarballs but not the .dsc, so `apt-get source` fetches both
# and then stops; we check them against the checksums of the source index and unpack by hand.
fetch_lammps_source() {
  local deps=$repo/.deps tree=$repo/.deps/$lammps_tree_name
  if [ ! -f "$tree/src/version.h" ]; then
    enable_trixie_sources
    mkdir -p "$deps/download"
    echo "setup: fetching LAMMPS 4 Feb 2025 (Debian source package lammps $lammps_debian_version)" >&2
    (cd "$deps/download" && apt-get source -qq --download-only "lammps=$lammps_debian_version" >/dev/null 2>&1 || true)
    local sums
    sums=$(apt-cache showsrc lammps | awk -v v="$lammps_debian_version" '/^Package:/{ours=0} $0=="Version: "v{ours=1}
      ours && /^Checksums-Sha256:/{s=1;next} /^[^ ]/{s=0} ours && s && /tar/{print $1"  "$3}')
    (cd "$deps/download" && echo "$sums" | sha256sum --quiet -c -) \
      || { echo "setup: LAMMPS source tarballs missing or corrupt in $deps/download" >&2; exit 1; }
    rm -rf "$tree.partial" && mkdir -p "$tree.partial"
    # the manual, examples and benchmarks are not needed to build or test
    tar -xf "$deps"/download/lammps_*.orig.tar.xz -C "$tree.partial" --strip-components=1 \
      --exclude="$lammps_tree_name/doc" --exclude="$lammps_tree_name/examples" --exclude="$lammps_tree_name/bench"
    tar -xf "$deps"/download/lammps_*.debian.tar.xz -C "$tree.partial"
    # Debian's patches, less the one for the manual we do not unpack
    (cd "$tree.partial" && grep -v '^30_build_docs' debian/patches/series | while read -r p; do
       patch -p1 -s --no-backup-if-mismatch < "debian/patches/$p"
     done)
    mv "$tree.partial" "$tree"
    rm -rf "$deps/download"
  fi
  echo "$tree"
}

install_missing_packages
lammps_src=${LAMMPS_SOURCE_DIR:-$(fetch_lammps_source)}
[ -f "$lammps_src/src/version.h" ] || { echo "setup: $lammps_src is not a LAMMPS source tree (no src/version.h)" >&2; exit 1; }

# paths relative to the clone let ccache reuse objects across clones (CI builds a fresh one)
export CCACHE_BASEDIR="$repo"
cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=on \
  -DLAMMPS_SOURCE_DIR="$lammps_src" -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build "$build" -j"$(nproc)"
