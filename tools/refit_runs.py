#!/usr/bin/python3
"""Refit fix jam's JSON files in place from their CSV files with build/jam_refit (tools/jam_refit.cpp),
for runs whose restart files are gone: the fit entries are replaced, everything else is kept, and a
"refit" entry says by what and why. A file whose fits do not change is left alone. In the CSV file a
state halted below the floor that an older fix jam marked in equilibrium gets the 0 fix jam writes
now, so that the tools reading the column (tools/study_report.py) see what was fitted.
usage: tools/refit_runs.py [--jam-refit BUILD/jam_refit] --why TEXT JSON...   (needs Debian's python3)"""
import argparse
import json
import os
import subprocess

FIT_KEYS = ["phi_J", "phi_J_bounded", "phi_J_window_spread", "fit_phi_range", "beta", "Z_J", "Z_J_no_rattlers",
            "p_exponent", "G_exponent", "states_out_of_equilibrium"]


def mark_halted_states(csv_path, floor):
    lines = open(csv_path).read().split("\n")
    header = lines[0].split(",")
    stop, energy, equilibrium = header.index("stop"), header.index("energy"), header.index("equilibrium")
    marked = 0
    for k, line in enumerate(lines[1:], 1):
        fields = line.split(",")
        if len(fields) == len(header) and fields[stop] == "halt" and float(fields[energy]) < floor and fields[equilibrium] == "1":
            fields[equilibrium] = "0"
            lines[k] = ",".join(fields)
            marked += 1
    if marked:
        open(csv_path, "w").write("\n".join(lines))
    return marked


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--jam-refit", default=os.path.join(here, "..", "build", "jam_refit"))
    p.add_argument("--why", required=True)
    p.add_argument("json", nargs="+")
    a = p.parse_args()
    for path in a.json:
        record = json.load(open(path))
        out = subprocess.run([a.jam_refit, path[:-5] + ".csv", repr(record["parameters"]["floor"])],
                             capture_output=True, text=True, check=True).stdout
        fits = json.loads(out)
        marked = mark_halted_states(path[:-5] + ".csv", record["parameters"]["floor"])
        if marked:
            print(f"{path[:-5]}.csv: {marked} state halted below the floor marked out of equilibrium")
        changed = {k: (record[k], fits[k]) for k in FIT_KEYS if record.get(k) != fits[k]}
        if not changed:
            print(f"{path}: unchanged")
            continue
        record.update({k: fits[k] for k in FIT_KEYS})
        record["refit"] = {"by": "build/jam_refit", "why": a.why,
                           "before": {k: old for k, (old, _) in changed.items()}}
        with open(path, "w") as f:
            json.dump(record, f, indent=2)
            f.write("\n")
        phi = f"phi_J {changed['phi_J'][0]['value']:.4f} -> {fits['phi_J']['value']:.4f}" if "phi_J" in changed else ""
        print(f"{path}: refitted {phi}")


main()
