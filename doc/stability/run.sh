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
  # shear modulus of every state the fits use (the expansion states in the JSON's phi range)
  window=$(/usr/bin/python3 - "$dir/jam.csv" "$dir/jam.json" <<'PY'
import csv, json, sys
rows, j = list(csv.DictReader(open(sys.argv[1]))), json.load(open(sys.argv[2]))
first = max([k + 1 for k, r in enumerate(rows) if r["stage"] == "consolidate"] + [0])
lo, hi = j["fit_phi_range"] or (1, 0)
print(" ".join(r["step"] for r in rows[first:] if r["stage"] == "expand" and r["equilibrium"] == "1"
               and r["undone"] == "0" and lo <= float(r["phi"]) <= hi))
PY
)
  for step in $window; do
    [ -f "$dir/shear.$step" ] && continue
    "$lmp" -in "$here/in.shear" -var state "$dir/state.$step.restart" -log "$dir/log.shear.$step" -screen none
    grep '^SHEAR' "$dir/log.shear.$step" > "$dir/shear.$step"
  done
done
/usr/bin/python3 - "$out" "$n" <<'PY'
import csv, glob, json, math, os, sys
import scipy.stats
out, n = sys.argv[1], int(sys.argv[2])

def records_step(f):
    return int(f.rsplit("-", 1)[1].split(".")[0])

def shear_modulus(shape, step):
    # mean over the three simple shears; None where the state was not probed
    path = os.path.join(out, f"{shape}-{n}", f"shear.{step}")
    if not os.path.exists(path): return None
    g = [float(line.split()[2]) for line in open(path)]
    return sum(g) / len(g) if g else None

def fit_g_exponent(shape, jam):
    # slope of log G against log(phi - phi_J) over the fitted window (G > 0 only) with its 95%
    # Student interval; None below 3 states
    rows = {int(r["step"]): r for r in csv.DictReader(open(os.path.join(out, f"{shape}-{n}", "jam.csv")))}
    phi_j = jam["phi_J"]["value"]
    points = []
    for path in glob.glob(os.path.join(out, f"{shape}-{n}", "shear.*")):
        step = int(path.rsplit(".", 1)[1])
        g = shear_modulus(shape, step)
        dphi = float(rows[step]["phi"]) - phi_j if phi_j is not None else 0.0
        if g and g > 0 and dphi > 0: points.append((math.log(dphi), math.log(g)))
    if len(points) < 3: return None
    fit = scipy.stats.linregress(*zip(*points))
    return {"value": fit.slope, "ci95": scipy.stats.t.ppf(0.975, len(points) - 2) * fit.stderr,
            "points": len(points)}

records = []
for shape in ["tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"]:
    jam = json.load(open(os.path.join(out, f"{shape}-{n}", "jam.json")))
    files = sorted(glob.glob(os.path.join(out, f"{shape}-[0-9]*.modes.json")),
                   key=records_step)
    g_exponent = fit_g_exponent(shape, jam)
    for f in files:
        m = json.load(open(f))
        records.append({"shape": shape, "N": m["N"], "state": records_step(f),
                        "Z": m["Z"], "Z_J": jam["Z_J"]["value"], "rattlers": m["rattlers"],
                        "zero_modes": m["hessian"]["nontrivial_zero"], "negative_modes": m["hessian"]["negative"],
                        "stiffness_zero_modes": m["stiffness"]["nontrivial_zero"], "deficit": m["deficit"],
                        "lowest_nonzero": m["hessian"]["lowest_nonzero"],
                        "G": shear_modulus(shape, records_step(f)),
                        "p_exponent": jam.get("p_exponent", {}).get("value"),
                        "G_exponent": g_exponent and g_exponent["value"], "G_exponent_ci95": g_exponent and g_exponent["ci95"]})
json.dump(records, open(os.path.join(out, "summary.json"), "w"), indent=1)
print("| shape | state | Z | rattlers | deficit 6N_b - C_b - 3 | zero modes of K | zero modes of H | negative | lowest nonzero of H | G | p exponent | G exponent |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in records:
    p = "null" if r["p_exponent"] is None else f"{r['p_exponent']:.2f}"
    g = "null" if r["G"] is None else f"{r['G']:.2e}"
    b = "null" if r["G_exponent"] is None else f"{r['G_exponent']:.2f} ± {r['G_exponent_ci95']:.2f}"
    print(f"| {r['shape']} | {r['state']} | {r['Z']:.2f} | {r['rattlers']} | {r['deficit']} | {r['stiffness_zero_modes']} | "
          f"{r['zero_modes']} | {r['negative_modes']} | {r['lowest_nonzero']:.2e} | {g} | {p} | {b} |")
PY
