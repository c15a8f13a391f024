#!/usr/bin/python3
"""Plots of a fix jam run from its output files (PREFIX.csv, PREFIX.json):
  PREFIX_energy.png   energy against phi over consolidation and expansion, with the
                      contact-depth extrapolation to phi_J as inset (paper Fig. 2 style)
  PREFIX_scaling.png  log-log energy against phi - phi_J with the fitted exponent (Fig. 5 style)
usage: tools/plot_jam.py PREFIX [PREFIX ...]   (Debian's /usr/bin/python3 with numpy, matplotlib)
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(prefix):
    with open(prefix + ".csv") as f:
        rows = list(csv.DictReader(f))
    with open(prefix + ".json") as f:
        results = json.load(f)
    col = lambda name, stage: np.array([float(r[name]) for r in rows if r["stage"] == stage])
    data = {s: {k: col(k, s) for k in ("phi", "energy", "depth", "equilibrium")} for s in ("consolidate", "expand")}
    return data, results


def window(data, results):
    """the expansion states in equilibrium inside the fit's phi range"""
    e = data["expand"]
    low, high = results["fit_phi_range"]
    return (e["equilibrium"] == 1) & (e["depth"] > 0) & (e["phi"] >= low) & (e["phi"] <= high)


def plot_energy(prefix, data, results):
    phi_j, ci = results["phi_J"]["value"], results["phi_J"]["ci95"]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for stage, style in (("consolidate", "o-"), ("expand", "s-")):
        d = data[stage]
        keep = d["energy"] > 0
        ax.semilogy(d["phi"][keep], d["energy"][keep], style, ms=3, lw=0.8, label=stage)
    if phi_j is not None:
        ax.axvline(phi_j, color="k", ls="--", lw=0.8, label=f"$\\phi_J$ = {phi_j:.4f} $\\pm$ {ci:.4f}")
    ax.set_xlabel("$\\phi$")
    ax.set_ylabel("mean energy per particle $E$ / $Y V_p$")
    ax.legend(loc="upper left", fontsize=8)
    if phi_j is None:    # too few expansion states for a fit: no extrapolation to draw
        fig.tight_layout()
        fig.savefig(prefix + "_energy.png", dpi=120)
        return
    inset = ax.inset_axes([0.33, 0.1, 0.3, 0.33])    # below the consolidation branch
    e = data["expand"]
    keep, fitted = e["depth"] > 0, window(data, results)
    inset.plot(e["depth"][keep], e["phi"][keep], "s", ms=3, mfc="none", label="expansion")
    inset.plot(e["depth"][fitted], e["phi"][fitted], "s", ms=3, label="fitted")
    dd = np.linspace(0, e["depth"][fitted].max(), 20)
    slope = np.polyfit(e["depth"][fitted], e["phi"][fitted], 1)[0]
    inset.plot(dd, phi_j + slope * dd, "k-", lw=0.8)
    inset.set_xlabel("depth $d$", fontsize=7)
    inset.set_ylabel("$\\phi$", fontsize=7)
    inset.tick_params(labelsize=6)
    fig.tight_layout()
    fig.savefig(prefix + "_energy.png", dpi=120)


def plot_scaling(prefix, data, results):
    phi_j = results["phi_J"]["value"]
    if phi_j is None or results["beta"]["value"] is None:
        print(f"{prefix}: phi_J or beta undefined (too few expansion states), no scaling plot")
        return
    beta, ci = results["beta"]["value"], results["beta"]["ci95"]
    e = data["expand"]
    keep = (e["phi"] > phi_j) & (e["energy"] > 0) & (e["depth"] > 0)
    fitted = keep & window(data, results)
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.loglog(e["phi"][keep] - phi_j, e["energy"][keep], "s", ms=4, mfc="none", label="expansion states")
    x, y = e["phi"][fitted] - phi_j, e["energy"][fitted]
    ax.loglog(x, y, "s", ms=4, label="fitted (near jamming, in equilibrium)")
    if len(x) > 1:
        xx = np.geomspace(x.min(), x.max(), 20)
        c = np.exp(np.mean(np.log(y) - beta * np.log(x)))
        ax.loglog(xx, c * xx**beta, "k-", lw=0.8, label=f"$\\beta$ = {beta:.2f} $\\pm$ {ci:.2f}")
    ax.set_xlabel("$\\phi - \\phi_J$")
    ax.set_ylabel("$E$ / $Y V_p$")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(prefix + "_scaling.png", dpi=120)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for prefix in sys.argv[1:]:
        data, results = load(prefix)
        plot_energy(prefix, data, results)
        plot_scaling(prefix, data, results)
        print(f"wrote {prefix}_energy.png and {prefix}_scaling.png")


main()
