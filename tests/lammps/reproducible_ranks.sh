#!/usr/bin/env bash
# usage: reproducible_ranks.sh LMP TEST_SOURCE_DIR POTENTIALS_DIR WORKDIR
# pair_style polyhedron/overlap ... reproducible yes: the same bits on any number of ranks.
# - fix jam's whole protocol (12 tetrahedra, each rank count making its own start: create_atoms, then
#   reset_atoms id sort yes) on 1 and 2 ranks: the start and the final write_data line for line, the
#   CSV and JSON byte for byte;
# - a polyhedron/newton relaxation of a dense start on 1, 3 and 4 ranks (other decompositions:
#   3 x 1 x 1 and 2 x 2 x 1): the final positions, orientations, forces and torques (17 digits) and
#   the energy and pressure; 2000 polyhedron/fire and 300 polyhedron/cg iterations from the same start on 1
#   and 3 ranks, the same; 300 polyhedron/cg iterations resumed after 150 from a restart file written
#   inside them, on 1 and 3 ranks: the same bits, and the uninterrupted run's energy to 1e-10.
# The same protocol with plain sums is run on 1 and 2 ranks and whether it differs is reported (the
# plain sums' last bits follow the decomposition; that they differ is likely, not promised).
set -euo pipefail
lmp=$1 src=$2 potentials=$3 work=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 OPENBLAS_NUM_THREADS=1
mkdir -p "$work" && cd "$work"
rm -f jam_* data.* dump.* log.* start.*
fail=0
same() {    # what, file A, file B
  if cmp -s "$2" "$3"; then echo "same: $1"; else echo "FAIL: $1 differs ($2, $3)"; diff "$2" "$3" | head -6; fail=1; fi
}
"$lmp" -in "$src/in.reproducible_start" -log none -screen none -var potentials "$potentials" -var N 12 -var scale 0.42 -var start start.dense
for n in 1 2; do
  # the start made on each rank count (create_atoms, then IDs in spatial order)
  mpirun -np "$n" "$lmp" -in "$src/in.reproducible_start" -log none -screen none -var potentials "$potentials" -var N 12 \
    -var scale 1.0 -var start "start.jam$n"
  LC_ALL=C sort "start.jam$n" > "start.jam$n.sorted"
  for r in yes no; do
    mpirun -np "$n" "$lmp" -in "$src/in.reproducible_jam" -log "log.jam_$r$n" -screen none -var potentials "$potentials" \
      -var start "start.jam$n" -var reproducible "$r" -var out "$r$n"
  done
  LC_ALL=C sort "data.yes$n" > "data.yes$n.sorted"
done
same "start (create_atoms, reset_atoms id sort yes), 1 and 2 ranks" start.jam1.sorted start.jam2.sorted
same "fix jam CSV, 1 and 2 ranks" jam_yes1.csv jam_yes2.csv
same "fix jam JSON, 1 and 2 ranks" jam_yes1.json jam_yes2.json
same "final state (write_data), 1 and 2 ranks" data.yes1.sorted data.yes2.sorted
for n in 1 3 4; do
  mpirun -np "$n" "$lmp" -in "$src/in.reproducible_relax" -log "log.relax$n" -screen none -var potentials "$potentials" \
    -var start start.dense -var out "relax$n"
  grep '^ENERGY' "log.relax$n" > "energy.relax$n"
done
for n in 3 4; do
  same "relaxed state, forces and torques, 1 and $n ranks" dump.relax1 "dump.relax$n"
  same "energy and pressure, 1 and $n ranks" energy.relax1 "energy.relax$n"
done
iterations_on_1_and_3_ranks() {    # style iterations evaluations
  local tag=${1#polyhedron/}
  for n in 1 3; do
    mpirun -np "$n" "$lmp" -in "$src/in.reproducible_relax" -log "log.$tag$n" -screen none -var potentials "$potentials" \
      -var start start.dense -var out "$tag$n" -var style "$1" -var steps "$2" -var evals "$3"
    grep '^ENERGY' "log.$tag$n" > "energy.$tag$n"
  done
  same "$2 $1 iterations: state, forces and torques, 1 and 3 ranks" "dump.${tag}1" "dump.${tag}3"
  same "$2 $1 iterations: energy and pressure, 1 and 3 ranks" "energy.${tag}1" "energy.${tag}3"
}
iterations_on_1_and_3_ranks polyhedron/fire 2000 2000
iterations_on_1_and_3_ranks polyhedron/cg 300 3000
# polyhedron/cg resumed from a restart file written inside it (on 1 rank, after 150 of 300 iterations)
# goes on with its kept search: the same bits on 1 and 3 ranks, and the uninterrupted run's state to
# rounding (the resumed run rebuilds its atoms and lists from the file)
"$lmp" -in "$src/in.reproducible_relax" -log log.cg_whole -screen none -var potentials "$potentials" \
  -var start start.dense -var out cg_whole -var style polyhedron/cg -var steps 300 -var evals 1000000 -var checkpoint 150
for n in 1 3; do
  mpirun -np "$n" "$lmp" -in "$src/in.reproducible_relax" -log "log.cg_resumed$n" -screen none -var potentials "$potentials" \
    -var read read_restart -var start restart.cg_whole.150 -var out "cg_resumed$n" -var style polyhedron/cg -var steps 150 -var evals 1000000
  grep '^ENERGY' "log.cg_resumed$n" > "energy.cg_resumed$n"
done
same "polyhedron/cg resumed inside: state, forces and torques, 1 and 3 ranks" dump.cg_resumed1 dump.cg_resumed3
same "polyhedron/cg resumed inside: energy and pressure, 1 and 3 ranks" energy.cg_resumed1 energy.cg_resumed3
if grep -q "Resetting global fix info from restart file" log.cg_resumed1 \
  && /usr/bin/python3 - energy.cg_resumed1 log.cg_whole <<'PY'
import sys
resumed = float(open(sys.argv[1]).read().split()[1])
whole = float(next(l for l in open(sys.argv[2]) if l.startswith("ENERGY")).split()[1])
gap = abs(resumed - whole) / whole
print(f"polyhedron/cg resumed inside: energy {resumed!r} against the uninterrupted {whole!r} (relative {gap:.1e})")
sys.exit(0 if gap < 1e-10 else 1)
PY
then echo "same: polyhedron/cg resumed inside ends where the uninterrupted run ends"
else echo "FAIL: polyhedron/cg resumed inside does not go on as the uninterrupted run"; fail=1; fi
if cmp -s jam_no1.csv jam_no2.csv; then echo "plain sums: the same CSV on 1 and 2 ranks this time"; else echo "plain sums: the CSVs of 1 and 2 ranks differ, as they may"; fi
exit $fail
