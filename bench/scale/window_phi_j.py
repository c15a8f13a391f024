#!/usr/bin/python3
"""phi_J of whole jam runs refitted over other windows of their own equilibrium expansion states
(tools/study_report.py's window_phi_js: fix jam's window nearest jamming, the states farther out,
all of them), per run and as means with the paired change against fix jam's window. The paper does
not say which states it extrapolated. usage: bench/scale/window_phi_j.py DIR...   (DIR: jam_*.csv
and jam_*.json of one run)"""
import csv
import glob
import json
import os
import sys

from scipy import stats

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import study_report    # noqa: E402


def main():
    print("| run | fix jam's phi_J | near (refit) | far | all |\n|---|---|---|---|---|")
    found = []
    for folder in sys.argv[1:]:
        path = glob.glob(os.path.join(folder, "jam_*.json"))[0]
        record = {"jam": json.load(open(path)), "rows": list(csv.DictReader(open(path[:-5] + ".csv")))}
        w = study_report.window_phi_js(record)
        found.append((record["jam"]["phi_J"]["value"], w))
        cells = [f"{w[k]:.4f}" if w[k] is not None else "" for k in ("near", "far", "all")]
        print(f"| {folder} | {record['jam']['phi_J']['value']:.4f} | " + " | ".join(cells) + " |")
    for key in ("far", "all"):
        pairs = [(w["near"], w[key]) for _, w in found if w["near"] is not None and w[key] is not None]
        near, other = [p[0] for p in pairs], [p[1] for p in pairs]
        diff = [o - n for n, o in pairs]
        half = stats.t.ppf(0.975, len(diff) - 1) * stats.tstd(diff) / len(diff) ** 0.5
        print(f"{key}: mean {sum(other) / len(other):.4f} against {sum(near) / len(near):.4f}, paired "
              f"{sum(diff) / len(diff):+.4f} +- {half:.4f} over {len(diff)} runs, p = {stats.ttest_rel(other, near).pvalue:.2g}")


main()
