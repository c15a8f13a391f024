#!/usr/bin/env bash
# Stability of near-jamming packings: for each solid (N = 25, the examples' protocol, one start),
# a jam run that keeps a restart file per state (bench/relax/in.snapshots), then normal_modes on
# the last three equilibrium expansion states with contacts; writes OUT/summary.json (one record
# per solid and state) and OUT/<shape>-<step>.modes.{csv,json}.
# usage: doc/stability/run.sh OUT_DIR [N]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
lmp=$repo/build/lmp
out=$(mkdir -p "$1" && cd "$1" && pwd)
n=${2:-25}
for shape in tetrahedron cube octahedron dodecahedron icosahedron; do
  dir=$out/$shape-$n
  mkdir -p "$dir"
  [ -f "$dir/jam.json" ] || "$lmp" -in "$repo/bench/relax/in.snapshots" -var shape "$shape" -var N "$n" \
    -var dir "$dir" -var potentials "$repo/potentials" -log "$dir/log.snapshots" -screen none
  steps=$(/usr/bin/python3 - "$dir/jam.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
first = max([k + 1 for k, r in enumerate(rows) if r["stage"] == "consolidate"] + [0])
good = [r["step"] for r in rows[first:] if r["stage"] == "expand" and r["equilibrium"] == "1"
        and r["undone"] == "0" and float(r["energy"]) > 0]
print(" ".join(good[-3:]))
PY
)
  for step in $steps; do
    printf 'read_restart %s\nnormal_modes %s\n' "$dir/state.$step.restart" "$out/$shape-$step" > "$dir/in.modes"
    "$lmp" -in "$dir/in.modes" -log "$dir/log.modes.$step" -screen none
  done
done
/usr/bin/python3 - "$out" "$n" <<'PY'
import glob, json, os, sys
out, n = sys.argv[1], int(sys.argv[2])
records = []
for shape in ["tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"]:
    jam = json.load(open(os.path.join(out, f"{shape}-{n}", "jam.json")))
    files = sorted(glob.glob(os.path.join(out, f"{shape}-[0-9]*.modes.json")),
                   key=lambda f: int(f.rsplit("-", 1)[1].split(".")[0]))
    for f in files:
        m = json.load(open(f))
        records.append({"shape": shape, "N": m["N"], "state": int(f.rsplit("-", 1)[1].split(".")[0]),
                        "Z": m["Z"], "Z_J": jam["Z_J"]["value"], "rattlers": m["rattlers"],
                        "zero_modes": m["hessian"]["nontrivial_zero"], "negative_modes": m["hessian"]["negative"],
                        "stiffness_zero_modes": m["stiffness"]["nontrivial_zero"], "deficit": m["deficit"],
                        "lowest_nonzero": m["hessian"]["lowest_nonzero"],
                        "p_exponent": jam.get("p_exponent", {}).get("value"), "G_exponent": None})
json.dump(records, open(os.path.join(out, "summary.json"), "w"), indent=1)
print("| shape | state | Z | rattlers | deficit 6N_b - C_b - 3 | zero modes of K | zero modes of H | negative | lowest nonzero of H | p exponent |")
print("|---|---|---|---|---|---|---|---|---|---|")
for r in records:
    p = "null" if r["p_exponent"] is None else f"{r['p_exponent']:.2f}"
    print(f"| {r['shape']} | {r['state']} | {r['Z']:.2f} | {r['rattlers']} | {r['deficit']} | {r['stiffness_zero_modes']} | "
          f"{r['zero_modes']} | {r['negative_modes']} | {r['lowest_nonzero']:.2e} | {p} |")
PY
