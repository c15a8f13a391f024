#!/usr/bin/env bash
# N = 2000 tetrahedra with the package's defaults and the paper's D_E alone (-var de_only yes), 2 ranks
# (bench/README.md, "N = 2000 with the paper's criterion alone").
# Resumable: run again from anywhere; it goes on from jam_tetra_2000.restart, or with
# FROM=jam_tetra_2000.inside.a.restart (the newer of .a and .b) from inside a relaxation.
# PART=K names the log of this part. LMP_DIR: a copy of build/ (its lmp and liblammps.so.0), so that a
# rebuild cannot replace them under the running job. Each state's restart file is also kept as
# states/state.K.restart (not committed; the relaxation benchmark's snapshots are taken from there).
# DE_ONLY=no: the package's residual criterion instead, OUT_DIR=DIR: run in that folder instead of this one
# (bench/scale/tetra_2000_residual: OUT_DIR=bench/scale/tetra_2000_residual DE_ONLY=no .../run.sh).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../../.." && pwd)
[ -n "${OUT_DIR:-}" ] && mkdir -p "$OUT_DIR" && here=$(cd "$OUT_DIR" && pwd)
criterion=(-var de_only yes)
[ "${DE_ONLY:-yes}" = no ] && criterion=()
lmpdir=${LMP_DIR:-$repo/build}
part=${PART:-1}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export LD_LIBRARY_PATH=$lmpdir LAMMPS_POTENTIALS=$repo/potentials
cd "$here"
mkdir -p states
keep_states() {    # fix jam rewrites jam_tetra_2000.restart after each state; name a copy by the CSV's last step
  local last="" now
  while sleep 5; do
    now=$(stat -c %Y jam_tetra_2000.restart 2>/dev/null) || continue
    [ "$now" = "$last" ] && continue
    sleep 2
    cp jam_tetra_2000.restart "states/state.$(tail -1 jam_tetra_2000.csv | cut -d, -f2).restart"
    last=$now
  done
}
keep_states &
keeper=$!
trap 'kill $keeper' EXIT
from=()
[ -n "${FROM:-}" ] && from=(-var from "$FROM")
/usr/bin/time -v mpirun -np 2 --bind-to none -x LD_LIBRARY_PATH -x LAMMPS_POTENTIALS "$lmpdir/lmp" \
  -in "$repo/bench/scale/in.jam_scale" -var N 2000 -var subproblem krylov -var trust diagonal -var factor needed \
  -var stretch auto "${criterion[@]}" -var checkpoint 50 "${from[@]}" -log log.jam_tetra_2000.part$part
