#!/usr/bin/python3
"""The paper's engine against polyhedron/newton on the same starts: one folder per engine, each with
seedK/jam_*.json (in.jam_scale runs). Prints per-start phi_J, beta, Z_J, the residuals the expansion
states were left at, and over the starts the mean with its 95% interval and the paired change.
  bench/paper_engine/compare.py cg=DIR newton_de=DIR newton=DIR"""
import csv
import glob
import json
import os
import sys

from scipy import stats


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
        found[seed] = {"phi_J": d["phi_J"]["value"], "beta": d["beta"]["value"], "Z_J": d["Z_J"]["value"],
                       "iterations": sum(int(r["iterations"]) for r in rows),
                       "residuals": (min(residuals), max(residuals)) if residuals else (None, None)}
    return found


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
                f"{r['phi_J']:.4f}", f"{r['beta']:.2f}", f"{r['Z_J']:.2f}",
                f"{r['residuals'][0]:.1e}-{r['residuals'][1]:.1e}" if r["residuals"][0] is not None else ""]
        print(f"| {s} | " + " | ".join(cells) + " |")
    for n in engines:
        for key in ("phi_J", "beta", "Z_J"):
            values = [r[key] for r in data[n].values() if r[key] is not None]
            mean, half = interval(values)
            print(f"{n}: {key} = {mean:.4f} +- {half:.4f} ({len(values)} starts)")
    names = list(engines)
    for other in names[1:]:
        common = [s for s in seeds if s in data[names[0]] and s in data[other]]
        if len(common) < 2:
            continue
        diff = [data[names[0]][s]["phi_J"] - data[other][s]["phi_J"] for s in common]
        mean, half = interval(diff)
        p = stats.ttest_rel([data[names[0]][s]["phi_J"] for s in common], [data[other][s]["phi_J"] for s in common]).pvalue
        print(f"phi_J({names[0]}) - phi_J({other}) = {mean:+.4f} +- {half:.4f} over {len(common)} paired starts, p = {p:.2g}")


main()
