#!/usr/bin/python3
"""Whole jam runs side by side: how far each expansion got in equilibrium and what it fitted.
Each argument is LABEL=DIR, DIR holding one run's jam_*.csv, its jam_*.json when the run has
ended, and the LAMMPS logs of its parts (log*: their "Total wall time" lines are summed, and
polyhedron/newton's Hessians and factorizations over all its relaxations).
Prints a markdown table.
  bench/scale/trust_runs.py "seed 1, sphere=tetra_400_poles" "seed 1, diagonal=tetra_400_poles/diagonal_seed1"
"""
import csv
import glob
import json
import os
import re
import sys

FLOOR = 1e-11    # the expansion's energy floor of these runs (in.jam_scale's default)


def wall_seconds(folder):
    total, found = 0, False
    for log in glob.glob(os.path.join(folder, "log*")):
        for line in open(log, errors="replace"):
            m = re.match(r"Total wall time: (\d+):(\d+):(\d+)", line)
            if m:
                h, mnt, s = map(int, m.groups())
                total += 3600 * h + 60 * mnt + s
                found = True
    return total if found else None


def newton_counts(folder):
    hessians = factorizations = 0
    for log in glob.glob(os.path.join(folder, "log*")):
        for line in open(log, errors="replace"):
            m = re.search(r"polyhedron/newton: (\d+) Hessians .*?, (\d+) factorizations", line)
            if m:
                hessians += int(m.group(1))
                factorizations += int(m.group(2))
    return hessians, factorizations


def expansion(folder):
    (path,) = glob.glob(os.path.join(folder, "jam_*.csv"))
    rows = [r for r in csv.DictReader(open(path)) if r["stage"] == "expand" and float(r["energy"]) > FLOOR]
    return rows


def fit(folder):
    paths = glob.glob(os.path.join(folder, "jam_*.json"))
    return json.load(open(paths[0])) if paths else None


def row_for(label, folder):
    states = expansion(folder)
    good = [r for r in states if r["equilibrium"] == "1"]
    first_bad = next((r for r in states if r["equilibrium"] != "1"), None)
    cells = [label, f"{len(good)}/{len(states)}",
             f"{min(float(r['depth']) for r in good):.4f}" if good else "-",
             f"{float(first_bad['depth']):.4f} ({first_bad['stop']})" if first_bad else "none"]
    result = fit(folder)
    if result and result["phi_J"]["value"] is not None:
        lo, hi = result["fit_phi_range"]
        cells += [f"{result['phi_J']['value']:.4f} +- {result['phi_J']['ci95']:.4f} "
                  f"({result['phi_J']['points']} states, phi {lo:.3f}-{hi:.3f})",
                  f"{result['beta']['value']:.2f}", f"{result['Z_J']['value']:.2f}"]
    else:
        cells += ["(running)" if result is None else "-", "", ""]
    wall = wall_seconds(folder)
    cells.append(f"{wall / 60:.1f} min" if wall is not None else "-")
    cells += [str(n) for n in newton_counts(folder)]
    return "| " + " | ".join(cells) + " |"


def main(arguments):
    print("| run | expansion states above E/N 1e-11 in equilibrium | deepest in equilibrium | "
          "first out of equilibrium (stop) | phi_J | beta | Z_J | wall time (logs) | Hessians | factorizations |")
    print("|---|---:|---:|---|---|---:|---:|---:|---:|---:|")
    for argument in arguments:
        label, folder = argument.split("=", 1)
        print(row_for(label, folder))


if __name__ == "__main__":
    main(sys.argv[1:])
