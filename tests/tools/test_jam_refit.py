#!/usr/bin/python3
"""Checks of jam_refit (tools/jam_refit.cpp): it reproduces, number for number, the fits fix jam
wrote for the committed example runs, and a state halted below the floor that an old CSV marks in
equilibrium changes nothing; tools/study_report.py's window_phi_js gives fix jam's phi_J over fix
jam's own window. usage: test_jam_refit.py REPO_ROOT JAM_REFIT"""
import csv as csv_reader
import glob
import json
import os
import subprocess
import sys
import tempfile

from checks import check, finish    # tests/tools/checks.py, beside this script

root, tool = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(root, "tools"))
import study_report    # noqa: E402
FIT_KEYS = ["phi_J", "phi_J_bounded", "phi_J_window_spread", "fit_phi_range", "beta", "Z_J", "Z_J_no_rattlers",
            "p_exponent", "G_exponent", "states_out_of_equilibrium"]


def refit(csv, floor):
    return json.loads(subprocess.run([tool, csv, str(floor)], capture_output=True, text=True, check=True).stdout)


examples = sorted(glob.glob(os.path.join(root, "examples", "jam", "jam_*.csv")))
check("the examples' CSV files are there", len(examples) == 5, f"({len(examples)})")
for csv in examples:
    written = json.load(open(csv[:-4] + ".json"))
    again = refit(csv, written["parameters"]["floor"])
    differ = [k for k in FIT_KEYS if again[k] != written[k]]
    check(f"{os.path.basename(csv)}: the fits fix jam wrote", not differ, f"(differ: {differ})")
    near = study_report.window_phi_js({"jam": written, "rows": list(csv_reader.DictReader(open(csv)))})["near"]
    check(f"{os.path.basename(csv)}: window_phi_js over fix jam's window", written["phi_J_bounded"] or
          abs(near - written["phi_J"]["value"]) <= 1e-12, f"({near!r} against {written['phi_J']['value']!r})")

with tempfile.TemporaryDirectory() as work:
    csv = examples[0]
    lines = open(csv).read().splitlines()
    header = lines[0].split(",")
    row = lines[-1].split(",")
    col = {name: k for k, name in enumerate(header)}
    row[col["energy"]], row[col["stop"]], row[col["equilibrium"]], row[col["residual"]] = "1e-13", "halt", "1", "3.5"
    row[col["phi"]] = repr(float(row[col["phi"]]) * 0.99)
    old_style = os.path.join(work, "old.csv")
    open(old_style, "w").write("\n".join(lines + [",".join(row)]) + "\n")
    written = json.load(open(csv[:-4] + ".json"))
    again = refit(old_style, 1e-11)
    differ = [k for k in FIT_KEYS[:-1] if again[k] != written[k]]
    check("a halted state below the floor marked in equilibrium is not fitted", not differ, f"(differ: {differ})")
    check("and is counted out of equilibrium", again["states_out_of_equilibrium"] == written["states_out_of_equilibrium"] + 1)
    check("above a lower floor it is fitted", refit(old_style, 1e-14)["fit_phi_range"][0] < written["fit_phi_range"][0])
    bad = subprocess.run([tool, os.path.join(work, "missing.csv"), "1e-11"], capture_output=True, text=True)
    check("a missing file is an error naming it", bad.returncode != 0 and "missing.csv" in bad.stderr, bad.stderr.strip())

finish()
