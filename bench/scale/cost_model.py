#!/usr/bin/python3
"""Cost model of one force evaluation on LAMMPS's decomposition, fitted to bench/scale/scaling.csv:

    t(N, P) = a * n + b * g + c * g * (P > 1),   n = N / P particles per rank, g = ghosts per rank

a: pair work per owned particle, b: list and pair work per ghost, c: per ghost when ghosts come
from another rank (packing, exchange, the pairs across the boundary). Fitted by least squares in
relative error to the strong and weak cases (not the imbalanced ones), checked against each, and
extrapolated with ghosts of a cubic subdomain and an interconnect of stated latency and bandwidth.
usage: cost_model.py SCALING_CSV [PLOT.png]"""
import csv
import sys

import numpy as np

LATENCY_S = 2e-6             # assumed interconnect: 2 us per message
BANDWIDTH_BPS = 10e9         # 10 GB/s
GHOST_BYTES = 8 * 9          # x (3), quaternion (4), tag and type per ghost
DENSITY = 0.65               # particles per unit volume near jamming (unit-volume particles)
GHOST_CUTOFF = 2.798         # tetrahedra: sum of circumradii + skin 0.3 (the logs' ghost cutoff)


def ghosts(n):
    """Ghosts around a cubic subdomain of n particles: the shell of width GHOST_CUTOFF."""
    side = (n / DENSITY) ** (1.0 / 3.0)
    return DENSITY * ((side + 2 * GHOST_CUTOFF) ** 3 - side ** 3)


def main():
    rows = [r for r in csv.DictReader(open(sys.argv[1])) if not r["case"].endswith("balanced_1600_2")]
    n = np.array([float(r["N"]) / float(r["ranks"]) for r in rows])
    g = np.array([float(r["nghost_per_rank"]) for r in rows])
    many = np.array([1.0 if int(r["ranks"]) > 1 else 0.0 for r in rows])
    t = np.array([float(r["ms_per_evaluation"]) * 1e-3 for r in rows])
    design = np.column_stack([n, g, g * many])
    (a, b, c), *_ = np.linalg.lstsq(design / t[:, None], np.ones_like(t), rcond=None)
    print(f"a = {a * 1e6:.3f} us per particle, b = {b * 1e6:.3f} us per ghost, c = {c * 1e6:.3f} us per "
          f"ghost from another rank")
    print("| case | ranks | N | measured ms | model ms | model / measured |")
    print("|---|---:|---:|---:|---:|---:|")
    worst = 0.0
    for r, row in zip(rows, design):
        model = row @ np.array([a, b, c])
        ratio = model / (float(r["ms_per_evaluation"]) * 1e-3)
        worst = max(worst, abs(ratio - 1.0))
        print(f"| {r['case']} | {r['ranks']} | {r['N']} | {float(r['ms_per_evaluation']):.2f} | {model * 1e3:.2f} | {ratio:.2f} |")
    print(f"largest deviation: {worst:.0%}")
    if len(sys.argv) > 2:
        plot(rows, design @ np.array([a, b, c]), sys.argv[2])
    print("| N | ranks | particles per rank | ghosts per rank (model) | compute ms | exchange + wire ms | efficiency |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for total in (1e4, 1e5, 1e6):
        for ranks in (1, 10, 100, 1000):
            per = total / ranks
            if per < 100:
                continue
            gh = ghosts(per)
            compute = a * per + b * gh
            # c per ghost from other ranks, 6 face exchanges over the wire, two reductions of
            # log2(P) rounds (the minimizer's and the kernel check's)
            wire = 0.0 if ranks == 1 else c * gh + 6 * (LATENCY_S + gh / 6 * GHOST_BYTES / BANDWIDTH_BPS) + \
                2 * np.log2(ranks) * LATENCY_S
            serial = a * total + b * ghosts(total)
            efficiency = serial / (ranks * (compute + wire))
            print(f"| {total:.0e} | {ranks} | {per:.0f} | {gh:.0f} | {compute * 1e3:.2f} | {wire * 1e3:.3f} | {efficiency:.2f} |")


def plot(rows, model, path):
    """CPU time per particle and evaluation, measured and modelled, against N (1 and 2 ranks)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for ranks, colour in (("1", "C0"), ("2", "C1")):
        mine = sorted((int(r["N"]), float(r["ms_per_evaluation"]), m) for r, m in zip(rows, model) if r["ranks"] == ranks)
        x = np.array([float(v[0]) for v in mine])
        ax.plot(x, [1e3 * v[1] * int(ranks) / xx for v, xx in zip(mine, x)], "o", color=colour,
                label=f"{ranks} rank{'s' if ranks != '1' else ''}, measured")
        ax.plot(x, [1e6 * v[2] * int(ranks) / xx for v, xx in zip(mine, x)], "x--", color=colour, label="model")
    ax.set(xscale="log", xlabel="N (tetrahedra near jamming)", ylabel="CPU us per particle and force evaluation")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
