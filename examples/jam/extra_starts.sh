#!/usr/bin/env bash
# Three more random starts per solid (seeds 11-13 and 21-23), run like the examples, in OUT_DIR;
# prints a markdown table: phi_J, the lowest jammed phi of the expansion fitted, beta, Z_J, the worst fitted residual over
# max(ftol, floor), and the most iterations of one relaxation.
# usage: ./extra_starts.sh OUT_DIR [ranks]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)
ranks=${2:-2}
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$out"
sed "s#../../potentials#$here/../../potentials#" "$here/in.jam_common" > in.jam_common
for shape in tetrahedron cube octahedron dodecahedron icosahedron; do
  for k in 1 2 3; do
    name=${shape}_$k
    [ -f "jam_$name.json" ] && continue
    mpirun -np "$ranks" "$here/../../build/lmp" -in in.jam_common -var shape $shape -var name $name \
      -var seed_position $((10 + k)) -var seed_orientation $((20 + k)) -screen none -log log.$name
  done
done
/usr/bin/python3 - "$here/../../tools" <<'PY'
import csv, glob, json, sys
sys.path.insert(0, sys.argv[1])
from study_report import fitted_states, last_expansion
print("| start | phi_J | lowest jammed phi (fitted expansion) | beta | Z_J | worst fitted residual / max(ftol, floor) | most iterations |")
print("|---|---|---|---|---|---|---|")
for path in sorted(glob.glob("jam_*.json")):
    name = path[4:-5]
    j = json.load(open(path))
    rows = list(csv.DictReader(open(f"jam_{name}.csv")))
    jammed = [float(r["phi"]) for r in last_expansion(rows) if float(r["energy"]) > 0 and float(r["Z"]) > 0]
    fitted = fitted_states({"rows": rows, "jam": j})
    ftol = j["parameters"]["ftol"]
    worst = max((float(r["residual"]) / max(ftol, float(r["residual_floor"])) for r in fitted), default=float("nan"))
    its = max(int(r["iterations"]) for r in rows)
    f = lambda k, d: "undefined" if j[k]["value"] is None else f"{j[k]['value']:.{d}f} ± {j[k]['ci95']:.{d}f}"
    low = f"{min(jammed):.4f}" if jammed else "none"
    print(f"| {name} | {f('phi_J', 4)} | {low} | {f('beta', 2)} | {f('Z_J', 2)} | {worst:.2f} | {its} |")
PY
