"""Figures of the ensemble study (the paper's Figs. 3-6, 9, 11-13), drawn from the raw results."""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import study_report as sr  # noqa: E402

COLOURS = {"tetrahedron": "C0", "octahedron": "C1", "dodecahedron": "C2", "icosahedron": "C3", "cube": "C4",
           "truncated_tetrahedron": "C5", "cuboid": "C6"}
MARKERS = {"disordered": "o", "partially ordered": "s", "ordered": "*", "unfitted": "x"}


def draw(records, rows, psi, out):
    figures = []
    for function in (target_energy, spectrum, energy_scaling, system_size, radial, anisotropic, contacts, sphericity):
        made = function(records, rows, psi)
        if made is None:
            continue
        fig, name, caption = made
        fig.tight_layout()
        fig.savefig(os.path.join(out, name), dpi=110)
        plt.close(fig)
        figures.append((name, caption))
    return figures


def n25(records):
    return [r for r in records if r["N"] == 25 and r["E_t"] == 3.2e-5]


def excess(record, key):
    """(phi - phi_J, column) over the fitted states of a start."""
    phi_j = record["jam"]["phi_J"]["value"]
    states = sr.fitted_states(record)
    return (np.array([float(s["phi"]) - phi_j for s in states]), np.array([float(s[key]) for s in states]))


def target_energy(records, rows, psi):
    """Fig. 3: phi_J of start 1 against E_t, error bars the fit's 95% interval."""
    starts = [r for r in records if r["N"] == 25 and r["start"] == 1 and r["jam"]["phi_J"]["value"] is not None]
    if len({r["E_t"] for r in starts}) < 2:
        return None
    fig, ax = plt.subplots(figsize=(5, 4))
    for shape in sr.SHAPES:
        mine = sorted((r for r in starts if r["shape"] == shape), key=lambda r: r["E_t"])
        ax.errorbar([r["E_t"] for r in mine], [r["jam"]["phi_J"]["value"] for r in mine],
                    [r["jam"]["phi_J"]["ci95"] or 0 for r in mine], marker="o", capsize=3, label=shape,
                    color=COLOURS[shape])
    ax.set(xscale="log", xlabel="target energy $E_t$ / $Y V_p$", ylabel=r"$\phi_J$")
    ax.legend(fontsize=8)
    return fig, "fig3_target_energy.png", "Fig. 3: phi_J of start 1 of each solid (N = 25) against the target energy; bars: the depth fit's 95% interval."


def spectrum(records, rows, psi):
    """Fig. 4: phi_J of every N = 25 start, by phase, with the paper's phase means."""
    mine = n25(records)
    if not mine:
        return None
    fig, ax = plt.subplots(figsize=(6, 3.6))
    shapes = [s for s in sr.SHAPES if any(r["shape"] == s for r in mine)]
    for y, shape in enumerate(shapes):
        for r in (r for r in mine if r["shape"] == shape and r["jam"]["phi_J"]["value"] is not None):
            ax.plot(r["jam"]["phi_J"]["value"], y, MARKERS[r["phase"]], color=COLOURS[shape], ms=8, alpha=0.7)
        for (s, label), (phi, _) in sr.PAPER_PHI_J.items():
            if s == shape:
                ax.plot([phi, phi], [y - 0.35, y + 0.35], "k-", lw=1)
    ax.set_yticks(range(len(shapes)), shapes)
    ax.set_xlabel(r"$\phi_J$")
    for label, marker in MARKERS.items():
        ax.plot([], [], marker, color="grey", label=label)
    ax.legend(fontsize=7, loc="lower right")
    return fig, "fig4_spectrum.png", "Fig. 4: phi_J of every N = 25 start, marker by phase (rule in the text); black bars: the paper's phase means (Table I)."


def energy_scaling(records, rows, psi):
    """Fig. 5: E against phi for one start per shape and phase; E against phi - phi_J by phase."""
    mine = [r for r in n25(records) if r["phase"] != "unfitted"]
    if not mine:
        return None
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    shown = set()
    for r in mine:
        key = (r["shape"], r["phase"])
        if key not in shown:
            shown.add(key)
            states = [s for s in r["rows"] if s["equilibrium"] == "1"]
            axes[0].plot([float(s["phi"]) for s in states], [float(s["energy"]) for s in states], ".",
                         ms=3, color=COLOURS[r["shape"]], label=f"{r['shape']} ({r['phase']})")
        ax = axes[1] if r["phase"] == "disordered" else axes[2]
        d, e = excess(r, "energy")
        keep = d > 1e-6    # a bounded fit puts its lowest state at phi_J itself
        ax.loglog(d[keep], e[keep], MARKERS[r["phase"]] + "-", ms=3, lw=0.5, color=COLOURS[r["shape"]])
    for ax, slope in ((axes[1], 6), (axes[2], 2)):
        xy = np.concatenate([line.get_xydata() for line in ax.get_lines()]) if ax.get_lines() else np.ones((1, 2))
        x0, y0 = np.exp(np.median(np.log(xy), axis=0))
        x = x0 * np.array([0.3, 3.0])
        ax.loglog(x, y0 * (x / x0) ** slope, "k--", lw=1, label=f"slope {slope}")
        ax.set(xlabel=r"$\phi - \phi_J$", ylabel="E / N")
        ax.legend(fontsize=7)
    axes[0].set(yscale="log", xlabel=r"$\phi$", ylabel="E / N")
    axes[0].legend(fontsize=6)
    axes[1].set_title("disordered", fontsize=9)
    axes[2].set_title("ordered and partially ordered", fontsize=9)
    return fig, "fig5_energy_scaling.png", "Fig. 5: (a) E against phi, one start per solid and phase; (b, c) E against the excess density over the fitted states of every N = 25 start."


def system_size(records, rows, psi):
    """Fig. 6: phi_J against N, all starts, mean and 60% interval (the paper's)."""
    sizes = sorted({r["N"] for r in records if r["E_t"] == 3.2e-5})
    if len(sizes) < 2:
        return None
    fig, ax = plt.subplots(figsize=(5, 4))
    for shape in sr.SHAPES:
        points = []
        for n in sizes:
            phis = [r["jam"]["phi_J"]["value"] for r in records if r["shape"] == shape and r["N"] == n
                    and r["E_t"] == 3.2e-5 and r["jam"]["phi_J"]["value"] is not None]
            if phis:
                points.append((n, *sr.mean_interval(phis, 0.60)))
        ax.errorbar([p[0] for p in points], [p[1] for p in points], [p[2] or 0 for p in points], marker="o",
                    capsize=3, color=COLOURS[shape], label=shape)
    ax.errorbar([400], [0.623], [0.003], marker="D", color="k", capsize=3, ls="none", label="paper, tetrahedra N = 400")
    ax.set(xscale="log", xlabel="N", ylabel=r"$\phi_J$")
    ax.legend(fontsize=7)
    return fig, "fig6_system_size.png", "Fig. 6: phi_J against N (mean over starts, 60% Student-t interval as in the paper), all phases."


def radial(records, rows, psi):
    """Figs. 9 and 11: g(r) and face-face F(r) in units of R_min, largest N, averaged over starts."""
    largest = max(r["N"] for r in records)
    mine = [r for r in records if r["N"] == largest and r["E_t"] == 3.2e-5 and "g" in r["structure"]]
    if largest < 100 or not mine:
        return None
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for shape in sr.SHAPES:
        runs = [r["structure"] for r in mine if r["shape"] == shape]
        if not runs:
            continue
        # each start has its own R_min: onto a common grid of r / R_min before averaging
        reach = min(max(s["r_over_R_min"]) for s in runs)
        x = np.linspace(0.0, reach, 60)
        for ax, key in zip(axes, ("g", "F")):
            curves = []
            for s in runs:
                r = np.array(s["r_over_R_min"], float)
                y = np.array([np.nan if v is None else v for v in s[key]], float)
                known = np.isfinite(y)
                curves.append(np.interp(x, r[known], y[known], left=np.nan, right=np.nan))
            curves = np.array(curves)
            counts = np.isfinite(curves).sum(axis=0)    # F(r) is undefined below R_min
            mean = np.where(counts > 0, np.nansum(curves, axis=0) / np.maximum(counts, 1), np.nan)
            ax.plot(x, mean, "-", color=COLOURS[shape], label=f"{shape} ({len(runs)})")
    axes[0].set(xlabel=r"$r / R_{min}$", ylabel="g(r)")
    axes[1].set(xlabel=r"$r / R_{min}$", ylabel="F(r)")
    axes[0].legend(fontsize=7)
    return fig, "fig9_11_rdf_faceface.png", f"Figs. 9 and 11: radial distribution g(r) (ideal-gas normalized) and face-face correlation F(r) at N = {largest}, r in units of the closest centre distance R_min, mean over starts."


def anisotropic(records, rows, psi):
    """Fig. 10: cube pair correlations along and across the director, largest N, each start."""
    largest = max(r["N"] for r in records)
    mine = [r for r in records if r["N"] == largest and r["shape"] == "cube" and "longitudinal" in r["structure"]]
    if largest < 100 or not mine:
        return None
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    for k, r in enumerate(mine):
        x = r["structure"]["r_over_R_min"]
        ax.plot(x, r["structure"]["longitudinal"], "-", color=f"C{k}", label=f"start {r['start']} longitudinal (S = {r['structure']['S']:.3f})")
        ax.plot(x, r["structure"]["transverse"], "--", color=f"C{k}", label=f"start {r['start']} transverse")
    ax.set(xlabel=r"$r / R_{min}$", ylabel="pair count / its mean")
    ax.legend(fontsize=6)
    return fig, "fig10_cube_anisotropic.png", f"Fig. 10: {largest} cubes, pair separations projected on the nematic director (longitudinal) and on the plane normal to it (transverse), each divided by its mean over the bins."


def contacts(records, rows, psi):
    """Fig. 12: Z against phi - phi_J over fitted states of disordered N = 25 starts, Z_J + a dphi^(1/2) fits."""
    mine = [r for r in n25(records) if r["phase"] == "disordered"]
    if not mine:
        return None
    fig, ax = plt.subplots(figsize=(5, 4))
    for shape in sr.SHAPES:
        pairs = [excess(r, "Z") for r in mine if r["shape"] == shape]
        if not pairs:
            continue
        d = np.concatenate([p[0] for p in pairs])
        z = np.concatenate([p[1] for p in pairs])
        keep = d > 0
        d, z = d[keep], z[keep]
        ax.plot(d, z, ".", ms=3, color=COLOURS[shape], alpha=0.5)
        if len(d) >= 3:
            (a, z0), *_ = np.linalg.lstsq(np.column_stack([np.sqrt(d), np.ones_like(d)]), z, rcond=None)
            x = np.linspace(0, d.max(), 50)
            ax.plot(x, z0 + a * np.sqrt(x), "-", color=COLOURS[shape], label=f"{shape}: {z0:.2f} + {a:.1f} dphi^1/2")
    ax.set(xlabel=r"$\phi - \phi_J$", ylabel="Z")
    ax.legend(fontsize=7)
    return fig, "fig12_contacts.png", "Fig. 12: contact number against excess density, fitted states of the disordered N = 25 starts, with Z = Z_J + a (phi - phi_J)^(1/2) least-squares fits."


def sphericity(records, rows, psi):
    """Fig. 13: Z_J against sphericity (disordered N = 25 ensembles)."""
    mine = [r for r in rows if r["N"] == 25 and r["E_t"] == 3.2e-5 and r["phase"] == "disordered"]
    if not mine:
        return None
    fig, ax = plt.subplots(figsize=(5, 4))
    for r in mine:
        ax.errorbar(psi[r["shape"]], r["Z_J_mean"], r["Z_J_ci95"] or 0, marker="o", capsize=3,
                    color=COLOURS[r["shape"]], label=r["shape"])
    ax.axhline(6, color="grey", ls=":", lw=1)
    ax.axhline(12, color="grey", ls=":", lw=1)
    ax.set(xlabel=r"sphericity $\psi$", ylabel=r"$Z_J$")
    ax.legend(fontsize=7)
    return fig, "fig13_sphericity.png", "Fig. 13: Z_J of the disordered N = 25 ensembles (mean, 95% interval) against sphericity; dotted: 2 x 3 and 2 x 6 (isostatic spheres and rigid bodies)."


def draw_accuracy(accuracy, out):
    """Accuracy against time: the change of phi_J, beta and Z_J from each parameter's tightest value
    against the mean wall time per start."""
    if not accuracy:
        return []
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    parameters = sorted({r["parameter"] for r in accuracy})
    for ax, q in zip(axes, ("phi_J", "beta", "Z_J")):
        for k, parameter in enumerate(parameters):
            mine = sorted((r for r in accuracy if r["parameter"] == parameter and r[q + "_change"] is not None),
                          key=lambda r: r["wall_s_mean"])
            ax.errorbar([r["wall_s_mean"] for r in mine], [r[q + "_change"] for r in mine],
                        [r[q + "_change_ci95"] for r in mine], marker="o", capsize=3, color=f"C{k}", label=parameter)
            for r in mine:
                ax.annotate(sr.setting(r["value"]), (r["wall_s_mean"], r[q + "_change"]), fontsize=6,
                            xytext=(3, 3), textcoords="offset points")
        ax.axhline(0.0, color="grey", lw=0.8)
        ax.set(xlabel="wall time per start (s, one rank)", ylabel=f"{q} change from the tightest value")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "accuracy_time.png"), dpi=110)
    plt.close(fig)
    return [("accuracy_time.png", "Accuracy against time: for each parameter (colour) and value (label), the "
             "change of the 11-start mean of phi_J, beta and Z_J from the parameter's tightest value, with the two "
             "means' 95% intervals combined, against the mean wall time per start.")]
