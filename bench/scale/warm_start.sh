#!/usr/bin/env bash
# An N = 400 tetrahedron protocol whose first expansion state is started by the paper's CG
# (min_style polyhedron/cg) for CG_ITERATIONS iterations and then relaxed, like every other state,
# by polyhedron/newton with the package's defaults (bench/README.md, "N = 2000 with the paper's
# criterion alone"). The consolidation is tetra_400_ensemble/seedK's bit for bit (the same engine
# and seeds); K picks the seeds 1000+K / 2000+K. usage: bench/scale/warm_start.sh K [OUT_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
k=$1
out=$(mkdir -p "${2:-$here/tetra_400_warm_start/seed$k}" && cd "${2:-$here/tetra_400_warm_start/seed$k}" && pwd)
lmpdir=${LMP_DIR:-$repo/build}
export LD_LIBRARY_PATH=$lmpdir LAMMPS_POTENTIALS=$repo/potentials
lmp=("$lmpdir/lmp" -in "$here/in.jam_scale" -var N 400 -var seed_position $((1000 + k)) -var seed_orientation $((2000 + k)))
newton=(-var subproblem krylov -var trust diagonal -var factor needed -var stretch auto)
cd "$out"
# the consolidation: states up to the ensemble's first expansion state
first=$(grep -m1 '^expand' "$here/tetra_400_ensemble/seed$k/jam_tetra_400.csv" | cut -d, -f2)
"${lmp[@]}" "${newton[@]}" -var states $((first - 1)) -log log.jam_tetra_400.part1 -screen none
# the first expansion state by CG, until the checkpoint CG_ITERATIONS steps in writes a restart inside it
t0=$(printf 'read_restart jam_tetra_400.restart\nprint "STEP $(step)"\n' | "$lmpdir/lmp" -log none | sed -n 's/^STEP //p')
"${lmp[@]}" -var engine cg -var checkpoint $((t0 + ${CG_ITERATIONS:-2000})) -log log.jam_tetra_400.part2 -screen none &
cg=$!
while [ ! -f jam_tetra_400.inside.a.restart ]; do sleep 1; done
sleep 2
kill $cg; wait $cg || true
# then Newton from inside it, to the end of the protocol
"${lmp[@]}" "${newton[@]}" -var from jam_tetra_400.inside.a.restart -log log.jam_tetra_400.part3 -screen none
