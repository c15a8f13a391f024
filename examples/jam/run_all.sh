#!/usr/bin/env bash
# Runs the jamming examples on 2 ranks (all five, or those named: ./run_all.sh cube octa) and keeps
# their logs as reference logs, named the LAMMPS way: log.<LAMMPS version date>.<name>.g++.<ranks>.
set -euo pipefail
cd "$(dirname "$0")"
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
help=$(../../build/lmp -h)
version=$(awk '/^Large-scale/ {print $(NF-2) $(NF-1) substr($NF, 3, 2); exit}' <<< "$help")
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(tetra cube octa dodeca icosa)
for name in "${names[@]}"; do
  start=$SECONDS
  mpirun -np 2 ../../build/lmp -in in.jam_$name -screen none -log log.$version.jam_$name.g++.2
  echo "jam_$name: $((SECONDS - start)) s wall"
done
