#!/usr/bin/env bash
# usage: rank_invariance.sh LMP START_INPUT INPUT POTENTIALS_DIR WORKDIR RANKS...
# Makes a start with START_INPUT on one rank, runs INPUT under mpirun on each rank count and requires identical write_data output
# (atoms are written rank by rank, so lines are compared in sorted order).
set -euo pipefail
lmp=$1 start_input=$2 input=$3 potentials=$4 work=$5
shift 5
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p "$work" && cd "$work"
"$lmp" -in "$start_input" -log log.start -screen none -var potentials "$potentials" -var start start.data
reference=""
for n in "$@"; do
  mpirun -np "$n" "$lmp" -in "$input" -log "log.np$n" -screen none \
    -var potentials "$potentials" -var start start.data -var out "data.np$n"
  LC_ALL=C sort "data.np$n" > "data.np$n.sorted" && mv "data.np$n.sorted" "data.np$n"
  if [ -z "$reference" ]; then reference="data.np$n"; continue; fi
  if ! cmp -s "$reference" "data.np$n"; then
    echo "FAIL: $reference and data.np$n differ"; diff "$reference" "data.np$n" | head -20; exit 1
  fi
  echo "ranks $n: identical to $reference"
done
