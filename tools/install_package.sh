#!/usr/bin/env bash
# Add POLYHEDRON to a LAMMPS source tree as a package, the way LAMMPS's own packages are laid out:
# src/POLYHEDRON (copied, or linked with --link), cmake/Modules/Packages/POLYHEDRON.cmake, and its
# name on the tree's package lists. Then build the tree as usual with -D PKG_POLYHEDRON=on:
#   tools/install_package.sh /path/to/lammps
#   cmake -S /path/to/lammps/cmake -B build-lammps -D PKG_POLYHEDRON=on && cmake --build build-lammps
# Running it again refreshes the copy and changes nothing else.
set -euo pipefail
usage() { echo "usage: $0 [--link] LAMMPS_TREE" >&2; exit 2; }
link=no
[ "${1:-}" = --link ] && { link=yes; shift; }
[ $# -eq 1 ] || usage
repo=$(cd "$(dirname "$0")/.." && pwd)
tree=$(cd "$1" && pwd)
lists=$tree/cmake/CMakeLists.txt
[ -f "$tree/src/version.h" ] && [ -f "$lists" ] || { echo "install_package: $tree is not a LAMMPS source tree" >&2; exit 1; }

rm -rf "$tree/src/POLYHEDRON"
if [ $link = yes ]; then ln -s "$repo/src/POLYHEDRON" "$tree/src/POLYHEDRON"
else cp -r "$repo/src/POLYHEDRON" "$tree/src/POLYHEDRON"; fi
cp "$repo/cmake/POLYHEDRON.cmake" "$tree/cmake/Modules/Packages/POLYHEDRON.cmake"

# the standard package list (one name a line) and the list of packages with a CMake module
grep -q '^  POLYHEDRON$' "$lists" || sed -i 's/^  POEMS$/  POEMS\n  POLYHEDRON/' "$lists"
grep -q 'foreach(PKG_WITH_INCL KSPACE PYTHON POLYHEDRON ' "$lists" \
  || sed -i 's/foreach(PKG_WITH_INCL KSPACE PYTHON /foreach(PKG_WITH_INCL KSPACE PYTHON POLYHEDRON /' "$lists"
grep -q '^  POLYHEDRON$' "$lists" && grep -q 'PKG_WITH_INCL KSPACE PYTHON POLYHEDRON ' "$lists" \
  || { echo "install_package: $lists has no package list where this script expects it" >&2; exit 1; }
echo "POLYHEDRON installed in $tree; configure with -D PKG_POLYHEDRON=on"
