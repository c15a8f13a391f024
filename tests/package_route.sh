#!/usr/bin/env bash
# PackageRoute.PkgPolyhedronOn: copy a plain LAMMPS tree, add POLYHEDRON with tools/install_package.sh,
# build it with -D PKG_POLYHEDRON=on, then check that lmp -h lists the package and that the
# two-particle scene gives its closed-form energy.
#   package_route.sh LAMMPS_TREE WORK_DIR
set -euo pipefail
tree=$1 work=$2
repo=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$work"
# a fresh copy each time, so the test starts from a tree that has never seen the package
rm -rf "$work/lammps"
cp -r "$tree" "$work/lammps"
"$repo/tools/install_package.sh" "$work/lammps"
export CCACHE_BASEDIR=$work
launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$work/lammps/cmake" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -D PKG_POLYHEDRON=on \
  "${launcher[@]}" >"$work/configure.log"
cmake --build "$work/build" -j"$(nproc)" >"$work/build.log" || { tail -30 "$work/build.log"; exit 1; }
lmp=$work/build/lmp

"$lmp" -h | grep -A3 'Installed packages:' | tee "$work/packages.txt"
grep -qw POLYHEDRON "$work/packages.txt" || { echo "FAIL: lmp -h does not list POLYHEDRON"; exit 1; }
# the scene's closed-form overlap volume is in examples/two/in.two
cd "$repo/examples/two"
energy=$("$lmp" -in in.two -log none -echo none -nocite | awk '$1 == "Step" {getline; print $2}')
/usr/bin/python3 -c "
import math, sys
a = (6 * math.sqrt(2)) ** (1 / 3); R = a * math.sqrt(6) / 4; v = (0.1 / (4 * R / 3)) ** 3
e = float('$energy'); ok = abs(e - v) <= 1e-12 * v
print(f'package route: two-particle energy {e:.15g}, closed form {v:.15g}', 'ok' if ok else 'FAIL')
sys.exit(0 if ok else 1)"
