#!/usr/bin/python3
"""Relaxation benchmark results from the trace logs of run.sh:
  OUT_DIR/relax.csv  one row per relaxation (system, N, step, style, evaluations, wall time, final energy,
                     residual, residual floor, stopping criterion, energy above the best of the three)
  OUT_DIR/relax.md   the same as a markdown table
  OUT_DIR/relax.png  residual against CPU time for every relaxation (error against time)
usage: table.py OUT_DIR"""
import csv
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def parse(path):
    text = open(path).read()
    shape, n, step, style = os.path.basename(path)[:-4].rsplit("-", 3)
    final = re.search(r"^RELAXED energy (\S+) residual (\S+)", text, re.M)
    floor = re.search(r"residual floor of double-precision coordinates (\S+)", text)
    hessians = re.search(r"polyhedron/newton: (\d+) Hessians", text)
    trace, table = [], False
    for line in text.splitlines():
        words = line.split()
        if words[:2] == ["Step", "CPU"]:
            table = True
            continue
        if table and (not words or not words[0].isdigit()):
            table = False
        if table and len(words) == 4:
            trace.append((float(words[1]), float(words[3])))
    return {
        "system": shape, "N": int(n), "step": int(step), "style": style,
        "evaluations": int(re.search(r"Iterations, force evaluations = \d+ (\d+)", text).group(1)),
        "wall_s": float(re.search(r"Loop time of (\S+)", text).group(1)),
        "energy": float(final.group(1)), "residual": float(final.group(2)),
        "residual_floor": float(floor.group(1)) if floor else None,
        "hessians": int(hessians.group(1)) if hessians else 0,
        "stop": re.search(r"Stopping criterion = (.*)", text).group(1).strip(),
        "trace": trace,
    }


def main():
    out = sys.argv[1]
    runs = [parse(p) for p in sorted(glob.glob(os.path.join(out, "trace", "*.log"))) if "RELAXED" in open(p).read()]
    best = {}
    for r in runs:
        key = (r["system"], r["N"], r["step"])
        best[key] = min(best.get(key, float("inf")), r["energy"])
    fields = ["system", "N", "step", "style", "evaluations", "hessians", "equivalent_evaluations", "wall_s", "energy", "energy_above_best", "residual",
              "residual_floor", "stop"]
    with open(os.path.join(out, "relax.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        for r in runs:
            b = best[(r["system"], r["N"], r["step"])]
            r["energy_above_best"] = (r["energy"] - b) / b if b > 0 else 0.0
            # a Hessian is 24 pair-gradient calls per touching pair; a force evaluation is one
            r["equivalent_evaluations"] = r["evaluations"] + 24 * r["hessians"]
            w.writerow(r)
    with open(os.path.join(out, "relax.md"), "w") as f:
        f.write("| system | N | step | style | evaluations (+ 24 per Hessian) | wall s | residual | floor | "
                "(E - E_best)/E_best | stop |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|\n")
        for r in runs:
            floor = f"{r['residual_floor']:.1e}" if r["residual_floor"] is not None else ""
            f.write(f"| {r['system']} | {r['N']} | {r['step']} | {r['style']} | {r['equivalent_evaluations']} | "
                    f"{r['wall_s']:.2f} | "
                    f"{r['residual']:.1e} | {floor} | {r['energy_above_best']:.1e} | {r['stop']} |\n")
    keys = sorted(best)
    cols = 3
    rows = (len(keys) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 3 * rows), squeeze=False)
    colours = {"cg": "C0", "fire": "C1", "newton": "C2", "krylov": "C3", "diagonal": "C4", "needed": "C5", "rule": "C6",
               "pcg": "C7"}
    for ax, key in zip(axes.flat, keys):
        for r in runs:
            if (r["system"], r["N"], r["step"]) == key and r["trace"]:
                t, res = zip(*r["trace"])
                ax.loglog([max(x, 1e-4) for x in t], res, color=colours[r["style"]], label=r["style"], lw=1)
        ax.axhline(1e-10, color="k", ls=":", lw=0.8)
        ax.set_title(f"{key[0]} N={key[1]} step {key[2]}", fontsize=8)
        ax.set_xlabel("CPU time / s", fontsize=7)
        ax.set_ylabel("relative residual", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.legend(fontsize=6)
    for ax in list(axes.flat)[len(keys):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "relax.png"), dpi=110)
    print(f"wrote {out}/relax.csv, relax.md, relax.png ({len(runs)} relaxations)")


main()
