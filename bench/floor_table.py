#!/usr/bin/python3
"""Markdown tables from Google Benchmark CSV output on stdin, the fastest repetition of each
benchmark kept (on a shared machine the minimum is what the load leaves alone):
  floor_table.py          bench_overlap's kernel, qhull_oracle, floor_f1, floor_f2 (bench/floor.sh):
                          the kernel against the qhull oracle and against its work floor
  floor_table.py --ab REV bench/kernel_ab.sh's current/ and baseline/ kernels, REV naming the baseline"""
import csv
import sys

SOLIDS = ["tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"]
REGIMES = ["separated", "touching", "deep", "packing"]


def fastest(stream):
    best = {}
    for row in csv.reader(stream):
        if len(row) < 4 or row[0] == "name" or row[0].endswith(("_mean", "_median", "_stddev", "_cv")):
            continue
        best[row[0]] = min(best.get(row[0], float("inf")), float(row[3]))
    return best


def floor_tables(best):
    print("| pair | separated | touching | deep | packing | qhull touching | ratio | qhull deep | ratio |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for solid in SOLIDS:
        k = [best[f"kernel/{solid}/{regime}"] for regime in REGIMES]
        q = [best[f"qhull_oracle/{solid}/{regime}"] for regime in ("touching", "deep")]
        print(f"| {solid} | {k[0]:.0f} ns | {k[1]:.0f} ns | {k[2]:.0f} ns | {k[3]:.0f} ns | {q[0] / 1000:.1f} us | {q[0] / k[1]:.0f}x "
              f"| {q[1] / 1000:.1f} us | {q[1] / k[2]:.0f}x |")
    print()
    print("| pair | regime | kernel | F1 | F2 | kernel / F1 | kernel / F2 |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for solid in SOLIDS:
        for regime in REGIMES:
            k, f1, f2 = (best[f"{what}/{solid}/{regime}"] for what in ("kernel", "floor_f1", "floor_f2"))
            print(f"| {solid} | {regime} | {k:.0f} ns | {f1:.1f} ns | {f2:.1f} ns | {k / f1:.1f}x | {k / f2:.1f}x |")


def ab_table(best, rev):
    print(f"| pair | regime | baseline ({rev}) | current | speed-up |")
    print("|---|---|---:|---:|---:|")
    for solid in SOLIDS:
        for regime in REGIMES:
            b, c = best[f"baseline/{solid}/{regime}"], best[f"current/{solid}/{regime}"]
            print(f"| {solid} | {regime} | {b:.0f} ns | {c:.0f} ns | {b / c:.2f}x |")


if __name__ == "__main__":
    measured = fastest(sys.stdin)
    if len(sys.argv) == 3 and sys.argv[1] == "--ab":
        ab_table(measured, sys.argv[2])
    else:
        floor_tables(measured)
