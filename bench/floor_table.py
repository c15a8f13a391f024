#!/usr/bin/python3
"""Markdown tables of the overlap kernel against the qhull oracle and against its work floor from
bench_overlap's CSV output on stdin (kernel, qhull_oracle, floor_f1, floor_f2 benchmarks); the
fastest repetition of each is kept."""
import csv
import sys

SOLIDS = ["tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"]
REGIMES = ["separated", "touching", "deep"]

best = {}
for row in csv.reader(sys.stdin):
    if len(row) < 4 or row[0] == "name" or row[0].endswith(("_mean", "_median", "_stddev", "_cv")):
        continue
    best[row[0]] = min(best.get(row[0], float("inf")), float(row[3]))

print("| pair | separated | touching | deep | qhull touching | ratio | qhull deep | ratio |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for solid in SOLIDS:
    k = [best[f"kernel/{solid}/{regime}"] for regime in REGIMES]
    q = [best[f"qhull_oracle/{solid}/{regime}"] for regime in REGIMES[1:]]
    print(f"| {solid} | {k[0]:.0f} ns | {k[1]:.0f} ns | {k[2]:.0f} ns | {q[0] / 1000:.1f} us | {q[0] / k[1]:.0f}x "
          f"| {q[1] / 1000:.1f} us | {q[1] / k[2]:.0f}x |")
print()
print("| pair | regime | kernel | F1 | F2 | kernel / F1 | kernel / F2 |")
print("|---|---|---:|---:|---:|---:|---:|")
for solid in SOLIDS:
    for regime in REGIMES:
        k, f1, f2 = (best[f"{what}/{solid}/{regime}"] for what in ("kernel", "floor_f1", "floor_f2"))
        print(f"| {solid} | {regime} | {k:.0f} ns | {f1:.1f} ns | {f2:.1f} ns | {k / f1:.1f}x | {k / f2:.1f}x |")
