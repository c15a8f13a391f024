#!/usr/bin/python3
"""The paper's engine against polyhedron/newton on the same starts: one folder per engine, each with
seedK/jam_*.json (in.jam_scale runs). Prints per-start phi_J, beta, Z_J, the residuals the expansion
states were left at, and over the starts the mean with its 95% interval and the paired change, of
phi_J and of Z_J; then the mean contact number of the expansion states above the energy floor in
quarter-decade bins of contact depth, which compares the engines' states without a fit, and Z_J
refitted (Z = Z_J + a (phi - phi_J)^1/2 with fix jam's phi_J, least squares, as fix jam fits it) over
fix jam's window without its state nearest jamming. Each start is labelled by doc/study's phase rule
(tools/study_report.py: nematic S of the final state, from its data.jam_* file, and beta; without the
data file by beta alone, ordered below 3); the means and pairs are over the disordered starts.
  bench/paper_engine/compare.py cg=DIR newton_de=DIR newton=DIR"""
import csv
import glob
import json
import math
import os
import sys

import numpy as np
from scipy import stats

REPO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(REPO, "tools"))
import study    # noqa: E402
import study_report    # noqa: E402

SHAPE_OF_PREFIX = {"tetra": "tetrahedron"}


def phase(beta, s):
    if s is None:
        return "unfitted" if beta is None else ("ordered" if beta < study_report.ORDERED_BETA else "disordered")
    return study_report.phase({"jam": {"beta": {"value": beta}}, "structure": {"S": s}})


def runs(folder):
    found = {}
    for path in glob.glob(os.path.join(folder, "seed*", "jam_*.json")):
        seed = int(os.path.basename(os.path.dirname(path))[4:])
        d = json.load(open(path))
        if not d.get("finished"):
            continue
        rows = list(csv.DictReader(open(path[:-5] + ".csv")))
        expand = [r for r in rows if r["stage"] == "expand" and float(r["energy"]) >= 1e-11]
        residuals = [float(r["residual"]) for r in expand[1:]]
        name = os.path.basename(path)[4:-5]    # jam_PREFIX_N.json
        prefix = name.rsplit("_", 1)[0]
        data_file = os.path.join(os.path.dirname(path), f"data.jam_{name}")
        s = study.structure_of(data_file, SHAPE_OF_PREFIX.get(prefix, prefix),
                               os.path.join(REPO, "potentials", "platonic.poly"))["S"] if os.path.exists(data_file) else None
        window = study_report.fitted_states({"jam": d, "rows": rows})
        found[seed] = {"phi_J": d["phi_J"]["value"], "beta": d["beta"]["value"], "Z_J": d["Z_J"]["value"],
                       "Z_J_without_nearest": z_j_without_nearest(window, d["phi_J"]["value"]),
                       "S": s, "phase": phase(d["beta"]["value"], s),
                       "depth_Z": [(float(r["depth"]), float(r["Z"])) for r in expand],
                       "iterations": sum(int(r["iterations"]) for r in rows),
                       "residuals": (min(residuals), max(residuals)) if residuals else (None, None)}
    return found


def z_j_without_nearest(window, phi_j):
    """The intercept of Z against (phi - phi_J)^1/2 over the window less its lowest phi."""
    kept = sorted(window, key=lambda r: float(r["phi"]))[1:]
    if len(kept) < 3:
        return None
    return study_report.line_intercept(np.sqrt([float(r["phi"]) - phi_j for r in kept]), [float(r["Z"]) for r in kept])


def ordered(run):
    return run["phase"] != "disordered"


def interval(values):
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, float("nan")
    sd = stats.tstd(values)
    return mean, stats.t.ppf(0.975, n - 1) * sd / n ** 0.5


def main():
    engines = dict(arg.split("=", 1) for arg in sys.argv[1:])
    data = {name: runs(folder) for name, folder in engines.items()}
    seeds = sorted(set().union(*[set(d) for d in data.values()]))
    print("| seed | " + " | ".join(f"{n}: phi_J | beta | Z_J | expansion residuals" for n in engines) + " |")
    print("|---|" + "---|---|---|---|" * len(engines))
    for s in seeds:
        cells = []
        for n in engines:
            r = data[n].get(s)
            cells += ["", "", "", ""] if r is None else [
                f"{r['phi_J']:.4f}" + (f" ({r['phase']})" if ordered(r) else ""), f"{r['beta']:.2f}", f"{r['Z_J']:.2f}",
                f"{r['residuals'][0]:.1e}-{r['residuals'][1]:.1e}" if r["residuals"][0] is not None else ""]
        print(f"| {s} | " + " | ".join(cells) + " |")
    for n in engines:
        kept = [r for r in data[n].values() if not ordered(r)]
        labelled = sum(r["S"] is not None for r in data[n].values())
        print(f"{n}: {len(data[n]) - len(kept)} of {len(data[n])} starts not disordered ({labelled} labelled with S)")
        for key in ("phi_J", "beta", "Z_J", "Z_J_without_nearest"):
            values = [r[key] for r in kept if r[key] is not None]
            mean, half = interval(values)
            print(f"{n}: {key} = {mean:.4f} +- {half:.4f} ({len(values)} starts)")
    names = list(engines)
    for other in names[1:]:
        common = [s for s in seeds if s in data[names[0]] and s in data[other]
                  and not ordered(data[names[0]][s]) and not ordered(data[other][s])]
        if len(common) < 2:
            continue
        for key in ("phi_J", "Z_J", "Z_J_without_nearest"):
            if any(data[n][s][key] is None for n in (names[0], other) for s in common):
                continue
            first, second = [data[names[0]][s][key] for s in common], [data[other][s][key] for s in common]
            mean, half = interval([f - o for f, o in zip(first, second)])
            p = stats.ttest_rel(first, second).pvalue
            print(f"{key}({names[0]}) - {key}({other}) = {mean:+.4f} +- {half:.4f} over {len(common)} paired starts, p = {p:.2g}")
    print_z_by_depth(data)


def print_z_by_depth(data):
    bins = {}
    for n, found in data.items():
        for r in found.values():
            if ordered(r):
                continue
            for depth, z in r["depth_Z"]:
                bins.setdefault(math.floor(4 * math.log10(depth)), {}).setdefault(n, []).append(z)
    print("| contact depth | " + " | ".join(f"{n}: mean Z (states)" for n in data) + " |")
    print("|---|" + "---|" * len(data))
    for b in sorted(bins):
        cells = [f"{sum(v) / len(v):.2f} ({len(v)})" if (v := bins[b].get(n)) else "" for n in data]
        print(f"| {10 ** (b / 4):.4f}-{10 ** ((b + 1) / 4):.4f} | " + " | ".join(cells) + " |")


main()
