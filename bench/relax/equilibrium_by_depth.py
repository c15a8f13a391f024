#!/usr/bin/python3
"""How often fix jam's expansion states reach equilibrium, by contact depth and particle count:
a markdown table over the jam CSVs given (default: the study's runs at E_t = 3.2e-5 with default
settings, and bench/scale's N = 400 and 2000 runs). Per N and depth bin: states in equilibrium /
expansion states above the energy floor, and the median iterations of those in equilibrium.
  bench/relax/equilibrium_by_depth.py [CSV ...]"""
import csv
import glob
import os
import re
import statistics
import sys

BINS = [0.0, 0.002, 0.003, 0.005, 0.008, 0.012, float("inf")]
FLOOR = 1e-11    # the expansion's energy floor in every run counted here
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def default_files():
    study = [f for f in glob.glob(os.path.join(ROOT, "doc/study/raw/*_Et3.2e-05_s*.csv"))
             if re.search(r"_s\d+(_modulusno_subproblemkrylov)?\.csv$", f)]
    scale = glob.glob(os.path.join(ROOT, "bench/scale/*/jam_*_[0-9]*.csv"))
    return sorted(study) + sorted(scale)


def particle_count(path):
    m = re.search(r"_N(\d+)_", os.path.basename(path)) or re.search(r"jam_\w+?_(\d+)\.csv$", path)
    return int(m.group(1))


def depth_bin(depth):
    return max(i for i in range(len(BINS) - 1) if depth >= BINS[i])


def main(paths):
    counts, iterations = {}, {}
    for path in paths:
        n = particle_count(path)
        for row in csv.DictReader(open(path)):
            if row["stage"] != "expand" or float(row["energy"]) <= FLOOR:
                continue
            key = (n, depth_bin(float(row["depth"])))
            done, total = counts.get(key, (0, 0))
            relaxed = row["equilibrium"] == "1"
            counts[key] = (done + relaxed, total + 1)
            if relaxed:
                iterations.setdefault(key, []).append(int(row["iterations"]))
    labels = [f"depth {BINS[i]:g}-{BINS[i + 1]:g}" for i in range(len(BINS) - 1)]
    labels[-1] = f"depth >= {BINS[-2]:g}"
    print(f"{len(paths)} runs; each cell: states in equilibrium / expansion states above E/N = {FLOOR:g}, "
          "median iterations of those in equilibrium\n")
    print("| N | " + " | ".join(labels) + " |")
    print("|---:|" + "---:|" * len(labels))
    for n in sorted({k[0] for k in counts}):
        cells = []
        for b in range(len(labels)):
            done, total = counts.get((n, b), (0, 0))
            its = iterations.get((n, b))
            cells.append(f"{done}/{total}" + (f", {statistics.median(its):.0f}" if its else "") if total else "")
        print(f"| {n} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:] or default_files())
