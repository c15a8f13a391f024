#!/usr/bin/python3
"""Plot bench/etol_sweep.sh output: error of the relaxed energy (against the tightest tolerance)
and the torque-inclusive force norm, against the time the relaxation took.
usage: plot_etol.py etol.csv etol.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
ref = float(rows[-1]["energy"])
t = [float(r["seconds"]) for r in rows[:-1]]
err = [abs(float(r["energy"]) - ref) / ref for r in rows[:-1]]
fn = [float(r["fnorm"]) for r in rows[:-1]]
fig, ax = plt.subplots(figsize=(5.5, 4))
ax.loglog(t, err, "o-", label=f"|E - E_ref| / E_ref (E_ref: etol {rows[-1]['etol']})")
ax.loglog(t, fn, "s--", label="force norm incl. torques")
for r, x, y in zip(rows, t, err):
    ax.annotate(r["etol"], (x, y), fontsize=6, xytext=(3, 3), textcoords="offset points")
ax.set_xlabel("time of the relaxation (s, one core)")
ax.set_ylabel("error")
ax.set_title("Relaxation: accuracy against time (25 tetrahedra)", fontsize=9)
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print("wrote", sys.argv[2])
