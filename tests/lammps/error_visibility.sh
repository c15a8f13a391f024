#!/usr/bin/env bash
# Errors.VisibleWithRedirectedOutput: errors of the package reach a batch user whose output is
# redirected to a file, on 1 and 2 ranks: in stdout and in log.lammps. A zero quaternion in a data
# file is read by the rank that owns the atom (here rank 1 of 2); it is raised collectively by the
# next command that initializes the system, so rank 0 writes it to log.lammps too.
#   error_visibility.sh LMP POTENTIALS WORK_DIR
set -uo pipefail
lmp=$1 shapes=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cat > bad.data <<DATA
two cubes, the second with a zero quaternion, far on the +x side (rank 1 of 2 reads it)

2 atoms
1 atom types

0 10 xlo xhi
0 10 ylo yhi
0 10 zlo zhi

Atoms # polyhedron

1 1 1 1 1 1 0 0 0
2 1 9 9 9 0 0 0 0
DATA
printf 'units lj\natom_style polyhedron %s/platonic.poly cube\nread_data bad.data\nrun 0\n' "$shapes" > in.per_rank
printf 'units lj\natom_style polyhedron %s/platonic.poly rhombicuboctahedron\n' "$shapes" > in.collective
failed=0
check() {    # check NAME FILE PATTERN
  if grep -q "$3" "$2"; then echo "ok: $1"; else echo "FAIL: $1: '$3' not in $2"; failed=1; fi
}
for np in 1 2; do
  mpirun --oversubscribe -np $np "$lmp" -in in.collective -log log.collective.$np > out.collective.$np 2>&1 </dev/null
  check "collective error, $np rank(s), stdout" out.collective.$np "ERROR: atom_style polyhedron: shape rhombicuboctahedron is not in file"
  check "collective error, $np rank(s), log" log.collective.$np "ERROR: atom_style polyhedron: shape rhombicuboctahedron is not in file"
  mpirun --oversubscribe -np $np "$lmp" -in in.per_rank -log log.per_rank.$np > out.per_rank.$np 2>&1 </dev/null
  check "rank 1's atom, $np rank(s), stdout" out.per_rank.$np "ERROR: Invalid quaternion (0 0 0 0) for atom 2 in Atoms section"
  check "rank 1's atom, $np rank(s), log" log.per_rank.$np "ERROR: Invalid quaternion (0 0 0 0) for atom 2 in Atoms section"
done
exit $failed
