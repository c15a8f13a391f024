"""Tables, figures and summary.json of the ensemble study from its raw results (tools/study.py).

Phase rule (doc/study/index.rst): from a start's own numbers, never by hand. S is the App. E
nematic order of the final state with face normals as axes, beta the fitted energy exponent.
  ordered            S >= 0.99 and beta < 3   (face-face contacts: E ~ dphi^2; the paper's
                                               layered cubes and dodecahedra crystal)
  partially ordered  S >= 0.99 and beta >= 3  (aligned but jammed through edge-face contacts:
                                               the paper's 'cubes edge', beta near 4)
  disordered         S < 0.99                 (beta near 6)
  unfitted           no beta (fewer than 3 fitted states)
"""
import csv
import glob
import json
import os
import warnings

import numpy as np
from scipy import optimize, stats

import structure

ORDERED_S = 0.99
ORDERED_BETA = 3.0
PAPER_NAMES = {("cube", "ordered"): "layered cubes", ("cube", "partially ordered"): "cubes edge",
               ("dodecahedron", "ordered"): "dodecahedra crystal"}
# Table I (phi_J, 95% CI; psi) and Table II (beta, largest deviation) of the paper, N = 25, E_t = 3.2e-5
PAPER_PSI = {"tetrahedron": 0.671, "octahedron": 0.846, "dodecahedron": 0.910, "icosahedron": 0.939, "cube": 0.806}
PAPER_PHI_J = {("tetrahedron", "disordered"): (0.611, 0.037), ("octahedron", "disordered"): (0.677, 0.011),
               ("dodecahedron", "disordered"): (0.684, 0.009), ("icosahedron", "disordered"): (0.727, 0.029),
               ("cube", "disordered"): (0.773, 0.057), ("cube", "partially ordered"): (0.796, 0.051),
               ("dodecahedron", "ordered"): (0.838, None), ("cube", "ordered"): (0.926, None)}
PAPER_BETA = {("tetrahedron", "disordered"): (6.34, 0.92), ("dodecahedron", "disordered"): (5.44, 0.08),
              ("octahedron", "disordered"): (5.67, 0.24), ("icosahedron", "disordered"): (5.47, 0.58),
              ("cube", "disordered"): (5.49, 0.91), ("cube", "partially ordered"): (4.61, 0.29),
              ("dodecahedron", "ordered"): (2.22, 0.22), ("cube", "ordered"): (1.99, 0.14)}
PAPER_ORDERED_FREQUENCY = {"dodecahedron": 0.6, "cube": 0.5}    # Sec. IV A: crystal / layered
SHAPES = ["tetrahedron", "octahedron", "dodecahedron", "icosahedron", "cube", "truncated_tetrahedron", "cuboid"]


def value(fit, digits=4):
    return "undefined" if fit["value"] is None else f"{fit['value']:.{digits}f}"


def phase(record):
    beta = record["jam"]["beta"]["value"]
    if beta is None:
        return "unfitted"
    if record["structure"]["S"] < ORDERED_S:
        return "disordered"
    return "ordered" if beta < ORDERED_BETA else "partially ordered"


def phase_name(shape, label):
    return PAPER_NAMES.get((shape, label), label)


def load(out):
    records = []
    for path in sorted(glob.glob(os.path.join(out, "raw", "*.json"))):
        with open(path) as f:
            r = json.load(f)
        with open(path[:-5] + ".csv") as f:
            r["rows"] = list(csv.DictReader(f))
        r["phase"] = phase(r)
        records.append(r)
    return records


def last_expansion(rows):
    """The equilibrium states of the last expansion (a packing consolidated again after it
    rearranged starts a new one), steps undone left out."""
    last = max((k + 1 for k, r in enumerate(rows) if r["stage"] == "consolidate"), default=0)
    return [r for r in rows[last:] if r["stage"] == "expand" and r["equilibrium"] == "1" and r["undone"] == "0"]


def fitted_states(record):
    """The states the fits used: those of the last expansion inside the fit's phi range."""
    lo, hi = record["jam"]["fit_phi_range"] or (1.0, 0.0)
    return [r for r in last_expansion(record["rows"]) if lo <= float(r["phi"]) <= hi]


WINDOW, LEAST = 0.25, 4    # fix jam's fit window: depth <= WINDOW d_0, or the LEAST shallowest states


def expansion_windows(record):
    """The start's last-expansion states (phi, E, depth; depth and energy > 0), nearest first in
    phi order: all, nearest jamming (fix jam's window: depth <= WINDOW d_0, or the LEAST shallowest)
    and farther out; None where there are none or no phi_J."""
    states = sorted(((float(r["phi"]), float(r["energy"]), float(r["depth"])) for r in last_expansion(record["rows"])
                     if float(r["energy"]) > 0.0 and float(r["depth"]) > 0.0), reverse=True)
    if not states or record["jam"]["phi_J"]["value"] is None:
        return None
    d0 = states[0][2]
    near = [s for s in states if s[2] <= WINDOW * d0]
    if len(near) < LEAST:
        near = sorted(states, key=lambda s: s[2])[:LEAST]
    return {"all": states, "near": near, "far": [s for s in states if s[2] > WINDOW * d0]}


def line_intercept(x, y):
    """Intercept of the least-squares line y = a + b x."""
    x = np.asarray(x, dtype=float)
    return float(np.linalg.lstsq(np.vstack([np.ones_like(x), x]).T, np.asarray(y, dtype=float), rcond=None)[0][0])


def window_phi_js(record):
    """phi_J refitted from the start's CSV as the intercept of phi against depth over the windows of
    expansion_windows (the near one is fix jam's, whose phi_J it reproduces unless fix jam bounded
    it); None for a window of fewer than 3 states."""
    windows = expansion_windows(record)
    if windows is None:
        return None
    return {key: line_intercept([s[2] for s in w], [s[0] for s in w]) if len(w) >= 3 else None
            for key, w in windows.items()}


def power_law_exponent(window, phi_j):
    """Least-squares slope of log E against log(phi - phi_j) over the states above phi_j; None
    where fewer than 3."""
    above = [s for s in window if s[0] > phi_j]
    if len(above) < 3:
        return None
    return float(np.polyfit(np.log([s[0] - phi_j for s in above]), np.log([s[1] for s in above]), 1)[0])


def window_betas(record):
    """beta refitted from the start's CSV with its own phi_J over three windows of its last
    expansion's states: nearest jamming (fix jam's window; on the study's N = 25 starts it gives
    fix jam's beta to within 5e-7, the CSV keeping 10 digits), farther out and all of them; None
    where fewer than 3 states of a window lie above phi_J."""
    windows = expansion_windows(record)
    if windows is None:
        return None
    phi_j = record["jam"]["phi_J"]["value"]
    return {key: power_law_exponent(windows[key], phi_j) for key in ("near", "far", "all")}


BETA_STEP = 5e-4    # phi_J's change for beta's derivative by central differences


def beta_against_phi_j(record, target):
    """How fix jam's beta (its nearest window) depends on phi_J: d beta / d phi_J (central
    differences, BETA_STEP) and the shift of phi_J that makes it `target` (None where the window
    cannot reach it with 3 states above phi_J); None where the start has no fit."""
    windows = expansion_windows(record)
    if windows is None:
        return None
    near, phi_j = windows["near"], record["jam"]["phi_J"]["value"]
    lower, upper = power_law_exponent(near, phi_j - BETA_STEP), power_law_exponent(near, phi_j + BETA_STEP)
    if lower is None or upper is None:
        return None
    shift = None
    if target is not None:
        # beta falls as phi_J rises towards the states; phi_J may rise until 3 states stay above it
        highest = sorted(s[0] for s in near)[-3] - 1e-12
        miss = lambda d: power_law_exponent(near, phi_j + d) - target
        lo, hi = -0.05, highest - phi_j
        with warnings.catch_warnings():
            # a phi_J just below the third state puts one log far from the others: poorly conditioned, not wrong
            warnings.simplefilter("ignore", np.exceptions.RankWarning if hasattr(np, "exceptions") else np.RankWarning)
            if miss(lo) * miss(hi) < 0.0:
                shift = float(optimize.brentq(miss, lo, hi, xtol=1e-10))
    return {"slope": (upper - lower) / (2.0 * BETA_STEP), "shift": shift}


def mean_interval(values, level=0.95):
    """Mean and the half-width of its Student-t interval; None where fewer than 2 values."""
    v = np.asarray(values, float)
    if len(v) < 2:
        return (float(v[0]) if len(v) else None), None
    return float(v.mean()), float(stats.t.ppf(0.5 + level / 2, len(v) - 1) * v.std(ddof=1) / np.sqrt(len(v)))


def binomial_interval(k, n):
    ci = stats.binomtest(k, n).proportion_ci(0.95, method="exact")
    return [float(ci.low), float(ci.high)]


def sphericity(poly, shape):
    """psi = pi^(1/3) (6 V)^(2/3) / A of the shape as stored (Table I's psi)."""
    vertices, faces = structure.read_shape(poly, shape)
    area = volume = 0.0
    for f in faces:
        p = vertices[f]
        for a, b in zip(p[1:-1], p[2:]):
            area += 0.5 * np.linalg.norm(np.cross(a - p[0], b - p[0]))
            volume += np.dot(p[0], np.cross(a, b)) / 6.0
    return float(np.pi ** (1 / 3) * (6 * abs(volume)) ** (2 / 3) / area)


def random_orientation_s(poly, shape, n, samples=300):
    """Mean S of n uniformly random orientations (seeded): the finite-N floor that the App. E axis
    matching gives a disordered packing (higher with more axes to match)."""
    vertices, faces = structure.read_shape(poly, shape)
    axes = structure.unique_directions(structure.face_normals(vertices, faces))
    rng = np.random.default_rng(2010)
    values = []
    for _ in range(samples):
        q = rng.normal(size=(n, 4))
        values.append(structure.nematic_order(structure.rotation_matrices(q / np.linalg.norm(q, axis=1)[:, None]), axes)[0])
    return float(np.mean(values))


def groups(records):
    keys = sorted({(r["shape"], r["N"], r["E_t"]) for r in records},
                  key=lambda k: (SHAPES.index(k[0]), k[1], -k[2]))
    return [(k, [r for r in records if (r["shape"], r["N"], r["E_t"]) == k]) for k in keys]


def summary(records):
    out = []
    for (shape, n, target), ensemble in groups(records):
        fitted = [r for r in ensemble if r["phase"] != "unfitted"]
        ordered = sum(r["phase"] == "ordered" for r in fitted)
        out.append({"shape": shape, "N": n, "E_t": target, "phase": "all", "starts": len(ensemble),
                    "fitted": len(fitted), "ordered": ordered,
                    "partially_ordered": sum(r["phase"] == "partially ordered" for r in fitted),
                    "ordered_frequency": ordered / len(fitted) if fitted else None,
                    "ordered_ci95": binomial_interval(ordered, len(fitted)) if fitted else None})
        for label in ("disordered", "partially ordered", "ordered", "unfitted"):
            members = [r for r in ensemble if r["phase"] == label]
            if members:
                out.append(phase_record(shape, n, target, label, members))
    return out


def phase_record(shape, n, target, label, members):
    phi, phi_ci = mean_interval([r["jam"]["phi_J"]["value"] for r in members if r["jam"]["phi_J"]["value"] is not None])
    z, z_ci = mean_interval([r["jam"]["Z_J"]["value"] for r in members if r["jam"]["Z_J"]["value"] is not None])
    betas = np.array([r["jam"]["beta"]["value"] for r in members if r["jam"]["beta"]["value"] is not None])
    exponents = {key: [r["jam"][key]["value"] for r in members if r["jam"].get(key, {}).get("value") is not None]
                 for key in ("p_exponent", "G_exponent")}
    return {"shape": shape, "N": n, "E_t": target, "phase": phase_name(shape, label), "starts": len(members),
            "phi_J_mean": phi, "phi_J_ci95": phi_ci,
            "beta_mean": float(betas.mean()) if len(betas) else None,
            "beta_maxdev": float(np.abs(betas - betas.mean()).max()) if len(betas) else None,
            "Z_J_mean": z, "Z_J_ci95": z_ci,
            "p_exponent_mean": mean_or_none(exponents["p_exponent"]), "p_exponent_maxdev": max_deviation(exponents["p_exponent"]),
            "G_exponent_mean": mean_or_none(exponents["G_exponent"]), "G_exponent_maxdev": max_deviation(exponents["G_exponent"]),
            "S_mean": float(np.mean([r["structure"]["S"] for r in members])),
            "wall_s_mean": float(np.mean([r["wall_s"] for r in members]))}


def mean_or_none(values):
    return float(np.mean(values)) if len(values) else None


def max_deviation(values):
    return float(np.max(np.abs(np.asarray(values) - np.mean(values)))) if len(values) else None


def report(out, library):
    """library(record): the shape library of a start's shape."""
    everything = load(out)
    if not everything:
        raise SystemExit(f"no raw results in {out}/raw: run 'tools/study.py run MODE' first")
    # starts with settings off the paper's (the accuracy runs) stay out of the tables of the paper
    records = [r for r in everything if not r.get("settings")]
    variants = [r for r in everything if r.get("settings")]
    accuracy = accuracy_rows(variants)
    with open(os.path.join(out, "accuracy.json"), "w") as f:
        json.dump(accuracy, f, indent=1)
    rows = summary(records)
    libraries = {r["shape"]: library(r) for r in records}
    psi = {shape: sphericity(path, shape) for shape, path in libraries.items()}
    for r in rows:
        r["S_random_mean"] = random_orientation_s(libraries[r["shape"]], r["shape"], r["N"])
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(rows, f, indent=1)
    import study_figures    # matplotlib only where figures are drawn
    figures = study_figures.draw(records, rows, psi, out) + study_figures.draw_accuracy(accuracy, out)
    with open(os.path.join(out, "results.rst"), "w") as f:
        f.write(results_page(records, rows, psi, figures, accuracy))
    print(f"{len(everything)} starts: wrote {out}/summary.json, {out}/accuracy.json, {out}/results.rst and "
          f"{len(figures)} figures")


# the setting of each parameter taken as the most accurate (skin changes cost only; the trust
# region's shape changes the path, not the criterion, so its reference is the setting of the rest)
TIGHTEST = {"etol": 1e-14, "strain": -0.018, "gamma": 0.15, "E_t": 1e-6, "skin": 0.3, "trust": "sphere"}
PAPER_SETTING = {"etol": 1e-12, "strain": -0.036, "gamma": 0.3, "E_t": 3.2e-5, "skin": 0.3, "trust": "sphere"}


def variant_of(record):
    """(parameter, value) a start of the accuracy runs differs in, or ("paper", None)."""
    changed = {k: v for k, v in record["settings"].items() if k != "modulus"}
    if record["E_t"] != 3.2e-5:
        changed["E_t"] = record["E_t"]
    return next(iter(changed.items())) if changed else ("paper", None)


def accuracy_rows(variants):
    """Per parameter value: ensemble means of phi_J, beta and Z_J, their change from the tightest
    value of that parameter (the two intervals combined) and the mean wall time per start; the
    paper's setting appears once per parameter, as that parameter's value."""
    groups = {}
    for r in variants:
        groups.setdefault(variant_of(r), []).append(r)
    rows = []
    for (parameter, value), members in groups.items():
        entry = {"starts": len(members), "wall_s_mean": float(np.mean([m["wall_s"] for m in members]))}
        for q in ("phi_J", "beta", "Z_J"):
            entry[q], entry[q + "_ci95"] = mean_interval([m["jam"][q]["value"] for m in members
                                                          if m["jam"][q]["value"] is not None])
        if parameter == "paper":
            # a parameter whose paper value was also run as a variant of its own has that row instead
            rows += [dict(entry, parameter=p, value=PAPER_SETTING[p]) for p in TIGHTEST
                     if (p, PAPER_SETTING[p]) not in groups]
        else:
            rows.append(dict(entry, parameter=parameter, value=value))
    for r in rows:
        tight = next((t for t in rows if t["parameter"] == r["parameter"] and t["value"] == TIGHTEST[r["parameter"]]),
                     None)
        for q in ("phi_J", "beta", "Z_J"):
            known = tight is not None and r[q] is not None and tight[q] is not None
            r[q + "_change"] = r[q] - tight[q] if known else None
            r[q + "_change_ci95"] = float(np.hypot(r[q + "_ci95"] or 0.0, tight[q + "_ci95"] or 0.0)) if known else None
    return sorted(rows, key=lambda r: (r["parameter"], r["value"]))


def fmt(x, digits=3):
    return "--" if x is None else f"{x:.{digits}f}"


def table(header, lines):
    widths = [max(len(str(c)) for c in col) for col in zip(header, *lines)]
    rule = "  ".join("=" * w for w in widths)
    row = lambda cells: "  ".join(str(c).ljust(w) for c, w in zip(cells, widths)).rstrip()
    return "\n".join([rule, row(header), rule] + [row(l) for l in lines] + [rule, ""])


def window_table(records):
    """Table II's beta refitted over other windows of the same states (window_betas)."""
    lines = []
    for shape in SHAPES:
        for label in ("disordered", "partially ordered", "ordered"):
            members = [r for r in records if r["shape"] == shape and r["N"] == 25 and r["E_t"] == 3.2e-5
                       and r["phase"] == label]
            fits = [b for b in map(window_betas, members) if b]
            if not fits:
                continue
            cells = []
            for key in ("near", "far", "all"):
                values = [b[key] for b in fits if b[key] is not None]
                cells.append("--" if not values else f"{np.mean(values):.2f} ({len(values)})")
            v = PAPER_BETA.get((shape, label))
            lines.append([shape, phase_name(shape, label), *cells, "--" if v is None else pm(v[0], v[1], 2)])
    return ["beta at N = 25, E_t = 3.2e-5 refitted over other windows of each start's states, with its own phi_J: "
            "nearest jamming (depth <= d_0/4, fix jam's window), farther out (depth > d_0/4) and all "
            "(mean over the starts, in brackets how many had 3 states above phi_J)\n",
            table(["shape", "phase", "nearest (fix jam)", "farther", "all", "paper beta"], lines)]


def beta_phi_j_table(records):
    """Table II's beta against phi_J: how far phi_J would have to move for the paper's beta (whose
    Table II is of N = 25; the larger systems are compared with it too)."""
    lines = []
    for (shape, n, target), ensemble in groups(records):
        if target != 3.2e-5:
            continue
        for label in ("disordered", "partially ordered", "ordered"):
            paper = PAPER_BETA.get((shape, label))
            # the starts with a derivative, and their fix jam beta beside it
            fitted = [(r, f) for r in ensemble if r["phase"] == label
                      for f in [beta_against_phi_j(r, paper[0] if paper else None)] if f]
            if not fitted:
                continue
            fits = [f for _, f in fitted]
            shifts = [f["shift"] for f in fits if f["shift"] is not None]
            phi = PAPER_PHI_J.get((shape, label)) if n == 25 else None
            lines.append([shape, n, phase_name(shape, label), len(fits),
                          f"{np.mean([r['jam']['beta']['value'] for r, _ in fitted]):.2f}",
                          f"{-1e-3 * np.mean([f['slope'] for f in fits]):.2f}",
                          "--" if paper is None else pm(paper[0], paper[1], 2),
                          "--" if not shifts else f"{np.mean(shifts):+.1e} ({len(shifts)})",
                          "--" if not shifts else f"{np.min(shifts):+.1e} to {np.max(shifts):+.1e}",
                          "--" if phi is None or phi[1] is None else f"+- {phi[1]:.3f}"])
    return ["beta at E_t = 3.2e-5 against phi_J: its change for phi_J lower by 0.001 (fix jam's window, "
            "mean over the starts), and the shift of each start's phi_J that gives the paper's (N = 25) beta "
            "(mean, in brackets how many starts reach it; range), beside the half-width of the paper's N = 25 "
            "phi_J interval\n",
            table(["shape", "N", "phase", "starts", "beta", "beta change per -0.001", "paper beta",
                   "phi_J shift for it", "range", "paper phi_J"], lines)]


def setting(value):
    return value if isinstance(value, str) else f"{value:g}"


def accuracy_table(accuracy):
    if not accuracy:
        return []
    return ["Accuracy against time: tetrahedra, N = 25, 11 starts per setting, one parameter changed at a time "
            "from the paper's setting (no G probes); change from that parameter's tightest value (marked *), "
            "intervals of the two means combined\n",
            table(["parameter", "value", "starts", "wall s / start", "phi_J", "change", "beta", "change", "Z_J", "change"],
                  [[r["parameter"], setting(r["value"]) + (" *" if r["value"] == TIGHTEST[r["parameter"]] else ""),
                    r["starts"], fmt(r["wall_s_mean"], 1), pm(r["phi_J"], r["phi_J_ci95"], 4),
                    pm(r["phi_J_change"], r["phi_J_change_ci95"], 4), pm(r["beta"], r["beta_ci95"], 2),
                    pm(r["beta_change"], r["beta_change_ci95"], 2), pm(r["Z_J"], r["Z_J_ci95"], 2),
                    pm(r["Z_J_change"], r["Z_J_change_ci95"], 2)] for r in accuracy])]


def results_page(records, rows, psi, figures, accuracy):
    n25 = [r for r in rows if r["N"] == 25 and r["E_t"] == 3.2e-5]
    text = [".. generated by tools/study.py report from raw/; do not edit\n",
            f"Starts recorded: {len(records)}; LAMMPS {sorted({r['lammps'] for r in records})[0]}; "
            f"total wall time {sum(r['wall_s'] for r in records) / 60:.1f} min of one rank each.\n",
            "Table I: phi_J at N = 25, E_t = 3.2e-5 (mean and 95% Student-t interval over the starts of a phase)\n",
            table(["shape", "phase", "starts", "psi (paper)", "phi_J", "paper phi_J", "Z_J", "S", "S random"],
                  [[r["shape"], r["phase"], r["starts"], f"{psi[r['shape']]:.3f} ({fmt(PAPER_PSI.get(r['shape']))})",
                    pm(r["phi_J_mean"], r["phi_J_ci95"], 4), paper_phi(r), pm(r["Z_J_mean"], r["Z_J_ci95"], 2),
                    fmt(r["S_mean"], 4), fmt(r["S_random_mean"], 3)]
                   for r in n25 if r["phase"] != "all"]),
            "Table II: beta at N = 25, E_t = 3.2e-5 (mean and largest deviation from it), with the pressure "
            "and shear-modulus exponents (not in the paper) the same way\n",
            table(["shape", "phase", "starts", "beta", "paper beta", "p exponent", "G exponent"],
                  [[r["shape"], r["phase"], r["starts"], pm(r["beta_mean"], r["beta_maxdev"], 2), paper_beta(r),
                    pm(r["p_exponent_mean"], r["p_exponent_maxdev"], 2), pm(r["G_exponent_mean"], r["G_exponent_maxdev"], 2)]
                   for r in n25 if r["phase"] not in ("all", "unfitted")]),
            "Ordering frequency (ordered starts among fitted ones; exact binomial 95% interval)\n",
            table(["shape", "N", "E_t", "ordered / fitted", "partially ordered", "frequency", "95% interval", "paper"],
                  [[r["shape"], r["N"], f"{r['E_t']:.1e}", f"{r['ordered']} / {r['fitted']}", r["partially_ordered"],
                    fmt(r["ordered_frequency"], 2),
                    "--" if r["ordered_ci95"] is None else f"[{r['ordered_ci95'][0]:.2f}, {r['ordered_ci95'][1]:.2f}]",
                    paper_frequency(r)]
                   for r in rows if r["phase"] == "all"]),
            "All ensembles by phase\n",
            table(["shape", "N", "E_t", "phase", "starts", "phi_J", "beta", "Z_J", "S", "wall s / start"],
                  [[r["shape"], r["N"], f"{r['E_t']:.1e}", r["phase"], r["starts"], pm(r["phi_J_mean"], r["phi_J_ci95"], 4),
                    pm(r["beta_mean"], r["beta_maxdev"], 2), pm(r["Z_J_mean"], r["Z_J_ci95"], 2), fmt(r["S_mean"], 4),
                    fmt(r["wall_s_mean"], 1)]
                   for r in rows if r["phase"] != "all"])]
    text += window_table(records)
    text += beta_phi_j_table(records)
    text += accuracy_table(accuracy)
    for name, caption in figures:
        text.append(f".. figure:: {name}\n\n   {caption}\n")
    return "\n".join(text)


def pm(x, dx, digits):
    return "--" if x is None else f"{x:.{digits}f}" + ("" if dx is None else f" +- {dx:.{digits}f}")


def paper_phi(r):
    v = PAPER_PHI_J.get((r["shape"], phase_key(r)))
    return "--" if v is None else pm(v[0], v[1], 3)


def paper_beta(r):
    v = PAPER_BETA.get((r["shape"], phase_key(r)))
    return "--" if v is None else pm(v[0], v[1], 2)


def paper_frequency(r):
    """Sec. IV: 60% of the dodecahedra crystallized, 50% of the cubes layered, the other N = 25
    spectra unimodal, no ordering at N = 100 and 400."""
    if r["shape"] not in PAPER_PSI or (r["N"] == 25 and r["E_t"] != 3.2e-5):
        return "--"    # the paper's spectra are of the Platonic solids at E_t = 3.2e-5
    return f"{PAPER_ORDERED_FREQUENCY.get(r['shape'], 0.0) if r['N'] == 25 else 0.0:.2f}"


def phase_key(r):
    """The rule's label of a summary record (whose phase carries the paper's name)."""
    return next((label for (shape, label), name in PAPER_NAMES.items() if shape == r["shape"] and name == r["phase"]),
                r["phase"])
