#!/usr/bin/python3
"""Compare in.pair_ranks results: forces/torques (1e-12 relative), the first 30 CG energies
(1e-9 relative) and the crystal energy relaxed by CG and by polyhedron/newton (1e-8 relative)
against the first rank count.
usage: compare_ranks.py RESULT_PREFIX RANKS..."""
import sys


def forces(path):
    rows, table = {}, False
    for line in open(path):
        if line.startswith("ITEM: ATOMS"):
            table = True
        elif table:
            v = line.split()
            rows[int(v[0])] = [float(x) for x in v[1:]]
    return rows


def log_values(path):
    energies, crystal, newton, in_min, table = [], None, None, False, False
    for line in open(path):
        if line.startswith("minimize"):
            in_min = True
        if line.split()[:1] == ["Step"]:
            table = in_min and not energies
            continue
        if line.startswith("Loop time"):
            table = False
        if table:
            energies.append(float(line.split()[1]))
        if line.startswith("CRYSTAL_ENERGY"):
            crystal = float(line.split()[1])
        if line.startswith("NEWTON_CRYSTAL_ENERGY"):
            newton = float(line.split()[1])
    return energies, crystal, newton


def main():
    prefix, ranks = sys.argv[1], sys.argv[2:]
    ref_f = forces(f"{prefix}.np{ranks[0]}.forces")
    ref_e, ref_c, ref_n = log_values(f"log.np{ranks[0]}")
    scale = max(abs(x) for row in ref_f.values() for x in row)
    assert len(ref_e) == 31, f"expected 31 CG energies, found {len(ref_e)}"
    assert ref_c is not None and ref_c > 0, "crystal energy missing"
    assert ref_n is not None and ref_n > 0, "polyhedron/newton crystal energy missing"
    failed = 0
    for n in ranks[1:]:
        f = forces(f"{prefix}.np{n}.forces")
        e, c, nc = log_values(f"log.np{n}")
        worst_f = max(abs(a - b) for t in ref_f for a, b in zip(ref_f[t], f[t])) / scale
        worst_e = max(abs(a - b) / abs(a) for a, b in zip(ref_e, e))
        worst_c = abs(c - ref_c) / ref_c
        worst_n = abs(nc - ref_n) / ref_n
        ok = (len(f) == len(ref_f) and len(e) == len(ref_e) and worst_f <= 1e-12 and worst_e <= 1e-9
              and worst_c <= 1e-8 and worst_n <= 1e-8)
        failed += not ok
        print(f"ranks {n}: forces/torques {worst_f:.2e}, CG energies {worst_e:.2e}, crystal {worst_c:.2e}, "
              f"Newton crystal {worst_n:.2e} "
              f"(relative to {ranks[0]} rank(s)) {'ok' if ok else 'FAIL'}")
    print(f"crystal energy {ref_c:.10e} (CG), {ref_n:.10e} (Newton), CG energy {ref_e[0]:.6e} -> {ref_e[-1]:.6e}")
    sys.exit(1 if failed else 0)


main()
