#!/usr/bin/python3
"""Table of bench/scale/scaling.sh's logs (log.CASE.ROUND; each case's fastest round): time per
force evaluation, its parallel efficiency, the timing breakdown, ghost counts and the CG
iterations' time per force evaluation.
usage: scaling_table.py OUT_DIR (writes OUT_DIR/scaling.csv, prints markdown)"""
import csv
import glob
import os
import re
import sys


def blocks(text):
    """(steps, loop seconds, breakdown {section: (min, avg, max)}, nlocal max, nghost ave) per run/minimize."""
    out = []
    for m in re.finditer(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text):
        rest = text[m.end():]
        section = {}
        for name in ("Pair", "Neigh", "Comm", "Modify", "Other"):
            row = re.search(rf"^{name}\s*\|([^\n]*)", rest, re.M)
            values = [float(v) for v in re.findall(r"[-+]?\d[\d.eE+-]*", row.group(1))] if row else []
            section[name] = values
        nlocal = re.search(r"Nlocal:\s+(\S+) ave\s+(\S+) max", rest)
        nghost = re.search(r"Nghost:\s+(\S+) ave", rest)
        out.append({"seconds": float(m.group(1)), "ranks": int(m.group(2)), "steps": int(m.group(3)),
                    "atoms": int(m.group(4)), "section": section,
                    "nlocal_max": float(nlocal.group(2)) if nlocal else None,
                    "nghost": float(nghost.group(1)) if nghost else None})
    return out


def main():
    out = sys.argv[1]
    rows = []
    for path in sorted(glob.glob(os.path.join(out, "log.*"))):
        text = open(path).read()
        b = blocks(text)
        evaluations = [x for x in b if x["steps"] > 0][0]    # the run at fixed positions
        cg = b[-1]
        cg_evals = int(re.findall(r"Iterations, force evaluations = (\d+) (\d+)", text)[-1][1])
        pair = evaluations["section"]["Pair"]
        rows.append({"case": os.path.basename(path)[4:].rsplit(".", 1)[0], "ranks": evaluations["ranks"], "N": evaluations["atoms"],
                     "ms_per_evaluation": 1e3 * evaluations["seconds"] / evaluations["steps"],
                     "pair_share": pair[1] / evaluations["seconds"] if pair else None,
                     "pair_imbalance": pair[2] / pair[1] if pair and pair[1] > 0 else None,
                     "comm_share": evaluations["section"]["Comm"][1] / evaluations["seconds"],
                     "nlocal_max": evaluations["nlocal_max"], "nghost_per_rank": evaluations["nghost"],
                     "cg_ms_per_evaluation": 1e3 * cg["seconds"] / cg_evals})
    fastest = {}
    for r in rows:    # each case's fastest round
        if r["case"] not in fastest or r["ms_per_evaluation"] < fastest[r["case"]]["ms_per_evaluation"]:
            fastest[r["case"]] = r
    rows = sorted(fastest.values(), key=lambda r: (r["case"].split("_")[0], r["N"], r["ranks"]))
    one_rank = {r["N"]: r["ms_per_evaluation"] for r in rows if r["ranks"] == 1}
    for r in rows:
        base = one_rank.get(r["N"])
        r["speedup"] = base / r["ms_per_evaluation"] if base else None
        r["us_per_particle_cpu"] = 1e3 * r["ms_per_evaluation"] * r["ranks"] / r["N"]
    with open(os.path.join(out, "scaling.csv"), "w") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print("| case | ranks | N | ms per force evaluation | CPU us per particle | speedup | Pair share | Pair max/avg | Comm share | ghosts per rank | CG: ms per evaluation |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    g = lambda x, f: "--" if x is None else format(x, f)
    for r in rows:
        print(f"| {r['case']} | {r['ranks']} | {r['N']} | {r['ms_per_evaluation']:.2f} | {r['us_per_particle_cpu']:.2f} | "
              f"{g(r['speedup'], '.2f')} | {g(r['pair_share'], '.1%')} | {g(r['pair_imbalance'], '.2f')} | "
              f"{r['comm_share']:.1%} | {g(r['nghost_per_rank'], '.0f')} | {r['cg_ms_per_evaluation']:.2f} |")


if __name__ == "__main__":
    main()
