#!/usr/bin/env bash
# The paper's engine against polyhedron/newton on the same N = 25 starts (seeds 100+K and 200+K, the
# study's), all with bench/scale/in.jam_scale:
#   cg         -var engine cg -var de_only yes      (min_style polyhedron/cg, D_E alone: the paper's method)
#   newton_de  the package's Newton, D_E alone      (fix jam ftol 1e10)
#   newton     the package's Newton and criterion   (D_E and residual 1e-10 of the mean contact force)
# usage: bench/paper_engine/run_ensemble.sh OUT [JOBS]   (JOBS processes at a time, default 2; a start
# whose JSON exists is skipped), then bench/paper_engine/compare.py cg=OUT/cg newton_de=OUT/newton_de newton=OUT/newton
# SHAPE (of platonic.poly, default tetrahedron), STARTS (default "1 2 ... 10") and ENGINES (default
# "newton newton_de cg") choose the runs; their files are jam_SHAPE_25.* (jam_tetra_25.* for tetrahedra).
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)
ln -sfn "$repo/potentials" "$out/potentials"    # in.jam_scale reads ../../potentials
shape=${SHAPE:-tetrahedron}
prefix=$([ "$shape" = tetrahedron ] && echo tetra || echo "$shape")
one() {    # engine K
  local engine=$1 k=$2 extra
  local dir=$out/$engine/seed$k
  [ -f "$dir/jam_${prefix}_25.json" ] && return 0
  mkdir -p "$dir" && cd "$dir"
  case $engine in
    cg) extra="-var engine cg -var de_only yes" ;;
    newton_de) extra="-var subproblem krylov -var trust diagonal -var factor needed -var stretch auto -var de_only yes" ;;
    newton) extra="-var subproblem krylov -var trust diagonal -var factor needed -var stretch auto" ;;
  esac
  # shellcheck disable=SC2086
  "${LMP:-$repo/build/lmp}" -in "$repo/bench/scale/in.jam_scale" -var N 25 -var shape "$shape" -var prefix "$prefix" $extra \
    -var seed_position $((100 + k)) -var seed_orientation $((200 + k)) -log log.lammps -screen none
}
export -f one
export out repo shape prefix
for engine in ${ENGINES:-newton newton_de cg}; do for k in ${STARTS:-$(seq 1 10)}; do echo "$engine $k"; done; done |
  xargs -P "${2:-2}" -L 1 bash -c 'one "$0" "$1"'
