#!/usr/bin/env bash
# Relaxation benchmark: the same near-jamming states relaxed by min_style cg (line forcezero),
# polyhedron/fire and polyhedron/newton, back to back on one machine, one rank.
# usage: bench/relax/run.sh OUT_DIR [shape:N ...]   (default: the five solids at N = 25, tetrahedron:100)
#        STYLES="newton krylov" bench/relax/run.sh ...   (default: cg fire newton; pcg is polyhedron/cg, the
#        paper's CG and line search, with the paper's D_E = 1e-12 alone, as cg; newton is
#        polyhedron/newton with min_modify subproblem exact, krylov with subproblem krylov, both with
#        trust sphere (in.relax's default; the package's is diagonal 0.01); diagonal is krylov
#        with min_modify trust diagonal 0.01, all with min_modify factor first; needed is diagonal with
#        min_modify factor needed, the package's default since 2026-12-22; rule is needed with
#        min_modify stretch rule, the package's default (auto) from N = 50 since 2026-12-22; the
#        others keep stretch length, the engine before it)
#        LMP=/path/to/lmp bench/relax/run.sh ...   (another build, e.g. an earlier release's)
#        SNAPSHOT_TRUST=diagonal SNAPSHOT_FACTOR=needed bench/relax/run.sh ...   (snapshots made by today's
#        engine, faster at N = 400; the N = 25 and 100 tables' snapshots: sphere, first)
#        SNAPSHOTS=DIR bench/relax/run.sh OUT tetrahedron:2000   (the snapshots of a jam run made elsewhere: DIR
#        holds its CSV, jam.csv or the one jam_*.csv, and a restart file per state, state.K.restart)
#        STEPS="78 86" bench/relax/run.sh ...   (these states instead of the choice below)
#        CAP=40000 STYLES="cg fire" bench/relax/run.sh ...   (another cap on force evaluations per relaxation)
# For each system: a jam run with a restart file per state (in.snapshots), then three snapshots:
# the state whose relaxation gave the consolidated state, and the last two equilibrium expansion
# states' predecessors, each strained affinely to the phi of the state it led to (in.relax).
# Writes OUT_DIR/trace/*.log (thermo traces), then table.py: OUT_DIR/relax.csv, relax.md, relax.png.
# Started again it skips the relaxations already done.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
lmp=${LMP:-$repo/build/lmp}
# restart files name their shape library by the path they were written with; this resolves it elsewhere
export LAMMPS_POTENTIALS=${LAMMPS_POTENTIALS:-$repo/potentials}
out=$(mkdir -p "$1" && cd "$1" && pwd)
shift
systems=("$@")
[ ${#systems[@]} -eq 0 ] && systems=(tetrahedron:25 cube:25 octahedron:25 dodecahedron:25 icosahedron:25 tetrahedron:100)
mkdir -p "$out/trace"

# evaluations cap per relaxation, so that FIRE's and CG's slow tails end in bounded time (CAP=M: M instead)
cap_for() { echo "${CAP:-$(( 2500000 / $1 ))}"; }

for system in "${systems[@]}"; do
  shape=${system%%:*} n=${system##*:}
  if [ -n "${SNAPSHOTS:-}" ]; then
    dir=$(cd "$SNAPSHOTS" && pwd)
    csv=$dir/jam.csv
    [ -f "$csv" ] || csv=$(ls "$dir"/jam_*.csv)
  else
    dir=$out/$shape-$n
    csv=$dir/jam.csv
    mkdir -p "$dir"
    [ -f "$dir/jam.json" ] || "$lmp" -in "$here/in.snapshots" -var shape "$shape" -var N "$n" -var dir "$dir" \
      -var potentials "$repo/potentials" -var trust "${SNAPSHOT_TRUST:-sphere}" -var factor "${SNAPSHOT_FACTOR:-first}" \
      -log "$dir/log.snapshots" -screen none
  fi
  # steps to benchmark: the consolidated state's relaxation and the last two equilibrium expansion states
  # (or STEPS), each with the strain that led to it
  steps=$(/usr/bin/python3 - "$csv" ${STEPS:-} <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
expand = [r for r in rows if r["stage"] == "expand"]
good = [r for r in expand if r["equilibrium"] == "1" and float(r["energy"]) > 0]
asked = [int(k) for k in sys.argv[2:]]
chosen = [r for r in rows if int(r["step"]) in asked] if asked else [expand[0]] + good[-2:]
for r in chosen:
    step = int(r["step"])
    before = next(p for p in rows if int(p["step"]) == step - 1)
    print(step, (float(before["phi"]) / float(r["phi"])) ** (1 / 3))
PY
)
  while read -r step scale; do
    snapshot=$dir/state.$((step - 1)).restart
    for name in ${STYLES:-cg fire newton}; do
      tag=$shape-$n-$step-$name
      [ -f "$out/trace/$tag.log" ] && grep -q "^RELAXED" "$out/trace/$tag.log" && continue
      subproblem=exact trust=sphere factor=first stretch=length
      case $name in
        cg) style=cg etol=1e-12 ftol=0 every=10 ;;
        pcg) style=polyhedron/cg etol=1e-12 ftol=0 every=10 ;;
        fire) style=polyhedron/fire etol=0 ftol=1e-10 every=100 ;;
        newton) style=polyhedron/newton etol=1e-12 ftol=1e-10 every=1 ;;
        krylov) style=polyhedron/newton etol=1e-12 ftol=1e-10 every=1 subproblem=krylov ;;
        diagonal) style=polyhedron/newton etol=1e-12 ftol=1e-10 every=1 subproblem=krylov trust=diagonal ;;
        needed) style=polyhedron/newton etol=1e-12 ftol=1e-10 every=1 subproblem=krylov trust=diagonal factor=needed ;;
        rule) style=polyhedron/newton etol=1e-12 ftol=1e-10 every=1 subproblem=krylov trust=diagonal factor=needed stretch=rule ;;
      esac
      "$lmp" -in "$here/in.relax" -var snapshot "$snapshot" -var scale "$scale" -var style "$style" -var dt 0.1 \
        -var etol $etol -var ftol $ftol -var maxeval "$(cap_for "$n")" -var every $every \
        -var subproblem $subproblem -var trust $trust -var factor $factor -var stretch $stretch -log "$out/trace/$tag.log" -screen none
    done
  done <<< "$steps"
done
/usr/bin/python3 "$here/table.py" "$out"
