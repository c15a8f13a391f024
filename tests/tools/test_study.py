#!/usr/bin/python3
"""The study driver end to end in quick mode (2 starts of tetrahedra and cubes, N = 25, 1 rank
each): an uninterrupted run, and a run killed (SIGKILL on the driver and its LAMMPS processes)
after its first finished start and started again, must record the same fits and states (bitwise:
one rank, restart files); a third start runs nothing; the report writes summary.json with the
issue's keys and phases from the documented rule. usage: test_study.py REPO_ROOT"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np

from checks import check, finish    # tests/tools/checks.py, beside this script

root = sys.argv[1]
driver = [sys.executable, os.path.join(root, "tools", "study.py")]
sys.path.insert(0, os.path.join(root, "tools"))
import study_report  # noqa: E402



def run(out):
    return subprocess.run(driver + ["run", "quick", "--out", out], capture_output=True, text=True)


def records(out):
    raw = os.path.join(out, "raw")
    names = sorted(n for n in os.listdir(raw) if n.endswith(".json"))
    return {n: (json.load(open(os.path.join(raw, n))), open(os.path.join(raw, n[:-5] + ".csv")).read()) for n in names}


def phase_rule():
    make = lambda s, beta: {"structure": {"S": s}, "jam": {"beta": {"value": beta}}}
    cases = [((0.95, 6.0), "disordered"), ((0.999, 4.5), "partially ordered"), ((1.0, 2.0), "ordered"),
             ((0.98, 2.0), "disordered"), ((1.0, None), "unfitted")]
    for (s, beta), expected in cases:
        got = study_report.phase(make(s, beta))
        check(f"phase rule S = {s}, beta = {beta}", got == expected, f"({got})")


def fit_windows():
    """Synthetic states with E = (phi - phi_J)^6 nearest jamming (depth <= d_0/4) and ^4 farther
    out: the three windows give 6, 4 and the exponent of the whole set's least squares."""
    phi_j, d0 = 0.6, 0.04
    rows = [{"stage": "consolidate", "phi": "0.9", "energy": "1e-5", "depth": str(d0), "equilibrium": "1", "undone": "0"}]
    dphis = [0.1, 0.08, 0.06, 0.05, 0.02, 0.01, 0.005, 0.002]
    for k, dphi in enumerate(dphis):
        depth = d0 * (dphi / dphis[0]) ** (2.0 if k >= 4 else 0.2)    # the last four at depth < d_0/4
        energy = dphi ** (6.0 if k >= 4 else 4.0) * (1.0 if k >= 4 else dphis[4] ** 2)
        rows.append({"stage": "expand", "phi": repr(phi_j + dphi), "energy": repr(energy), "depth": repr(depth),
                     "equilibrium": "1", "undone": "0"})
    got = study_report.window_betas({"rows": rows, "jam": {"phi_J": {"value": phi_j}}})
    check("refitted beta nearest jamming", abs(got["near"] - 6.0) < 1e-9, f"({got['near']})")
    check("refitted beta farther out", abs(got["far"] - 4.0) < 1e-9, f"({got['far']})")
    check("refitted beta over all states lies between", 4.0 < got["all"] < 6.0, f"({got['all']})")


def beta_against_phi_j():
    """E = (phi - 0.6)^6 exactly, fitted with a phi_J 0.002 too high: the shift back to 6 is -0.002,
    and beta's derivative is least squares' own over fix jam's window, -beta cov(x, -1/dphi) / var(x)
    with x = log dphi."""
    true_phi_j, beta = 0.6, 6.0
    dphis = np.array([0.1, 0.07, 0.05, 0.035, 0.025, 0.018, 0.013, 0.01])
    rows = [{"stage": "expand", "phi": repr(true_phi_j + d), "energy": repr(d ** beta), "depth": repr(0.01 * d),
             "equilibrium": "1", "undone": "0"} for d in dphis]
    exact = {"rows": rows, "jam": {"phi_J": {"value": true_phi_j}}}
    near = dphis[dphis <= 0.025]    # depth <= d_0/4: fix jam's window
    x = np.log(near)
    slope = -beta * np.cov(x, -1.0 / near, bias=True)[0, 1] / np.var(x)
    got = study_report.beta_against_phi_j(exact, beta)
    check("d beta / d phi_J of an exact power law", abs(got["slope"] / slope - 1.0) < 1e-2, f"({got['slope']} / {slope})")
    check("no shift where beta is already the target", abs(got["shift"]) < 1e-9, f"({got['shift']})")
    off = {"rows": rows, "jam": {"phi_J": {"value": true_phi_j + 0.002}}}
    got = study_report.beta_against_phi_j(off, beta)
    check("the shift that restores beta is phi_J's error", abs(got["shift"] + 0.002) < 1e-8, f"({got['shift']})")
    check("a target beyond the window's reach has no shift", study_report.beta_against_phi_j(off, 1e3)["shift"] is None)


with tempfile.TemporaryDirectory() as work:
    phase_rule()
    fit_windows()
    beta_against_phi_j()
    a, b = os.path.join(work, "a"), os.path.join(work, "b")
    first = run(a)
    check("uninterrupted quick run", first.returncode == 0, first.stdout[-300:] + first.stderr[-300:])

    killed = subprocess.Popen(driver + ["run", "quick", "--out", b], stdout=subprocess.DEVNULL, start_new_session=True)
    while killed.poll() is None and not (os.path.isdir(os.path.join(b, "raw")) and os.listdir(os.path.join(b, "raw"))):
        time.sleep(0.2)
    os.killpg(killed.pid, signal.SIGKILL)
    subprocess.run(["pkill", "-9", "-f", os.path.join(b, "work")])    # LAMMPS processes launched by mpirun
    killed.wait()
    recorded = sum(n.endswith(".json") for n in os.listdir(os.path.join(b, "raw")))
    again = run(b)
    check("killed run resumed", again.returncode == 0 and "recorded" in again.stdout, again.stdout.split("\n")[0])
    ra, rb = records(a), records(b)
    check("four starts recorded", len(ra) == 4 and sorted(ra) == sorted(rb), f"{sorted(ra)} / {sorted(rb)}")
    for name in ra:
        same = ra[name][0]["jam"] == rb[name][0]["jam"] and ra[name][1] == rb[name][1]
        check(f"{name}: same fits and states after the kill", same)
    third = run(b)
    check("a finished study runs nothing", "4 starts recorded, 0 to run" in third.stdout, third.stdout.split("\n")[0])

    r = next(iter(ra.values()))[0]
    check("record names seeds, settings, version, wall time",
          {"seed_position", "seed_orientation", "wall_s", "lammps", "ranks"} <= r.keys()
          and "parameters" in r["jam"] and r["lammps"].startswith("4 Feb 2025"), str(sorted(r.keys())))

    report = subprocess.run(driver + ["report", "--out", b], capture_output=True, text=True)
    check("report", report.returncode == 0, report.stdout + report.stderr[-500:])
    summary = json.load(open(os.path.join(b, "summary.json")))
    keys = {"shape", "N", "E_t", "phase", "starts", "phi_J_mean", "phi_J_ci95", "beta_mean", "beta_maxdev",
            "Z_J_mean", "Z_J_ci95"}
    phases = [s for s in summary if s["phase"] != "all"]
    check("summary records carry the issue's keys", phases and all(keys <= s.keys() for s in phases))
    totals = [s for s in summary if s["phase"] == "all"]
    check("ordering frequency with its binomial interval per shape",
          len(totals) == 2 and all(s["starts"] == 2 and 0 <= s["ordered_ci95"][0] <= s["ordered_ci95"][1] <= 1
                                   for s in totals))
    labels = {(x["shape"], study_report.phase_name(x["shape"], study_report.phase(x))) for _, (x, _) in rb.items()}
    check("every start's phase is in the summary", labels <= {(s["shape"], s["phase"]) for s in phases}, str(labels))
    check("results page has Tables I and II", all(t in open(os.path.join(b, "results.rst")).read()
                                                 for t in ("Table I", "Table II")))
    print(f"(the killed run had recorded {recorded} start(s) when it was killed)")

finish()
