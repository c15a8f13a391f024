#!/usr/bin/python3
"""Plot bench/accuracy_overlap output: relative error of V and |grad V| against overlap volume per
contact topology, and the time per kernel call. usage: plot_accuracy.py accuracy.csv accuracy.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
fig, (ax_err, ax_time) = plt.subplots(1, 2, figsize=(10, 4))
for topology in dict.fromkeys(r["topology"] for r in rows):
    sel = [r for r in rows if r["topology"] == topology]
    v = [float(r["volume"]) for r in sel]
    floor = 1e-17    # exact results drawn at the bottom of the axis
    line, = ax_err.loglog(v, [max(float(r["rel_error_volume"]), floor) for r in sel], "o-", ms=3, label=f"V, {topology}")
    ax_err.loglog(v, [max(float(r["rel_error_gradient"]), floor) for r in sel], "x--", ms=4, color=line.get_color(),
                  label=f"|grad V|, {topology}")
    ax_err.loglog(v, [float(r["rel_pose_rounding"]) for r in sel], ":", lw=1, color=line.get_color(),
                  label=f"rounding of the pose, {topology}")
    ax_time.semilogx(v, [float(r["ns_per_call"]) / 1000 for r in sel], "o-", ms=3, label=topology)
ax_err.axhline(2.2e-16, color="gray", lw=0.5)
ax_err.set_xlabel("overlap volume V / V_p")
ax_err.set_ylabel("relative error against the closed form")
ax_err.legend(fontsize=6)
ax_time.set_xlabel("overlap volume V / V_p")
ax_time.set_ylabel("time per call (us, V + gradients + torques)")
ax_time.set_ylim(bottom=0)
ax_time.legend(fontsize=7)
fig.suptitle("Overlap kernel: accuracy against overlap size (unit cubes, double precision)", fontsize=10)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print("wrote", sys.argv[2])
