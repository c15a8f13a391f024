#!/usr/bin/env bash
# usage: pair_ranks.sh LMP TEST_SOURCE_DIR POTENTIALS_DIR WORKDIR RANKS...
set -euo pipefail
lmp=$1 src=$2 potentials=$3 work=$4
shift 4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p "$work" && cd "$work"
"$lmp" -in "$src/in.pair_start" -log log.start -screen none -var potentials "$potentials" -var start start.data
for n in "$@"; do
  mpirun -np "$n" "$lmp" -in "$src/in.pair_ranks" -log "log.np$n" -screen none \
    -var potentials "$potentials" -var start start.data -var out "result.np$n"
done
/usr/bin/python3 "$src/compare_ranks.py" result "$@"
