#!/usr/bin/env bash
# Strong and weak scaling of the pair style on 1 and 2 ranks, with LAMMPS's timing breakdown and
# ghost counts, and an imbalanced case with and without `balance`; every case 3 times, the rounds
# one after the other (the table keeps each case's fastest round: the machine is shared); writes
# OUT/scaling.csv and prints a markdown table. usage: bench/scale/scaling.sh OUT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)
lmp="$here/../../build/lmp"
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
run() {    # name ranks nx ny nz steps [empty balance]
  [ -f "$out/log.$1.$round" ] || mpirun -np "$2" "$lmp" -in "$here/in.scaling" -var dir "$here/tetra_400" \
    -var nx "$3" -var ny "$4" -var nz "$5" -var steps "$6" -var empty "${7:-0}" -var balance "${8:-0}" \
    -log "$out/log.$1.$round" -screen none
}
for round in 1 2 3; do
run strong_1600_1 1 2 2 1 200
run strong_1600_2 2 2 2 1 200
run strong_12800_1 1 4 4 2 40
run strong_12800_2 2 4 4 2 40
run strong_102400_1 1 8 8 4 10
run strong_102400_2 2 8 8 4 10
run weak_3200_2 2 2 2 2 200
run weak_25600_2 2 4 4 4 40
run imbalanced_1600_2 2 2 2 1 200 1 0
run balanced_1600_2 2 2 2 1 200 1 1
done
/usr/bin/python3 "$here/scaling_table.py" "$out"
