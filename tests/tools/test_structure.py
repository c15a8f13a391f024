#!/usr/bin/python3
"""Checks of tools/structure.py on packings with known answers: an aligned simple-cubic crystal of
cubes (S = 1, face-face anti-alignment F = -1 at the nearest-neighbour distance, first g(r) peak
at R_min, longitudinal and transverse correlations only at lattice distances) and uniformly random orientations (S small);
the same packing read from a write_data file gives what its dump gives. usage: test_structure.py REPO_ROOT"""
import os
import subprocess
import sys
import tempfile

import numpy as np

from checks import check, finish    # tests/tools/checks.py, beside this script

root = sys.argv[1]
tool = os.path.join(root, "tools", "structure.py")
shapes = os.path.join(root, "potentials", "platonic.poly")


def write_dump(path, x, q, side):
    with open(path, "w") as f:
        f.write(f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{len(x)}\nITEM: BOX BOUNDS pp pp pp\n")
        for _ in range(3):
            f.write(f"0 {side}\n")
        f.write("ITEM: ATOMS id type x y z quatw quati quatj quatk v_one\n")    # as the examples write it
        for i, (p, r) in enumerate(zip(x, q)):
            f.write(f"{i + 1} 1 {p[0]} {p[1]} {p[2]} {r[0]} {r[1]} {r[2]} {r[3]} 1\n")


def write_data(path, x, q, side):
    """As write_data writes atom style polyhedron: atoms out of id order (S takes the first by id as
    its reference), image flags, a box not at 0."""
    with open(path, "w") as f:
        f.write(f"LAMMPS data file via write_data\n\n{len(x)} atoms\n1 atom types\n\n")
        for d in "xyz":
            f.write(f"-1.5 {side - 1.5} {d}lo {d}hi\n")
        f.write("\nMasses\n\n1 1\n\nPair Coeffs # polyhedron/overlap\n\n1 1\n\nAtoms # polyhedron\n\n")
        for i in reversed(range(len(x))):
            f.write(f"{i + 1} 1 {x[i][0] - 1.5} {x[i][1] - 1.5} {x[i][2] - 1.5} {q[i][0]} {q[i][1]} {q[i][2]} {q[i][3]} 0 1 -1\n")
        f.write("\nVelocities\n\n" + "".join(f"{i + 1} 0 0 0\n" for i in range(len(x))))


def run(dump, *extra):
    out = subprocess.run([sys.executable, tool, dump, shapes, "cube", "--out", dump, *extra],
                         capture_output=True, text=True, check=True).stdout
    s = float(out.split("nematic S")[1].split()[0])
    rows = np.genfromtxt(dump + "_rdf.csv", delimiter=",", names=True)
    return s, rows


with tempfile.TemporaryDirectory() as work:
    # 6x6x6 aligned cubes at spacing 1.02, all rotated by one common quaternion
    grid = np.array([[i, j, k] for i in range(6) for j in range(6) for k in range(6)], float) * 1.02 + 0.51
    common = np.array([0.9, 0.1, -0.3, 0.2])
    common /= np.linalg.norm(common)
    dump = os.path.join(work, "crystal.dump")
    write_dump(dump, grid, np.tile(common, (len(grid), 1)), 6 * 1.02)
    s, rows = run(dump, "--bins", "60")
    check("aligned crystal: S = 1", abs(s - 1.0) < 1e-12, f"S = {s:.15f}")
    first = rows[np.argmax(rows["g"] > 0)]
    width = rows["r_over_rmin"][1] - rows["r_over_rmin"][0]
    check("first g(r) shell at R_min", abs(first["r_over_rmin"] - 1.0) <= width, f"r/R_min = {first['r_over_rmin']:.4f}")
    check("face-face anti-alignment F = -1 there", abs(first["F"] + 1.0) < 1e-12, f"F = {first['F']:.15f}")
    # unrotated, the director is a lattice axis: separations project onto multiples of the spacing
    # along it and onto sqrt(i^2 + j^2) spacings across it
    dump = os.path.join(work, "aligned.dump")
    write_dump(dump, grid, np.tile([1.0, 0.0, 0.0, 0.0], (len(grid), 1)), 6 * 1.02)
    s, rows = run(dump, "--bins", "60")
    r = rows["r_over_rmin"]
    def only_at(column, distances):
        occupied = r[rows[column] > 0]
        return all(np.min(np.abs(occupied[:, None] - distances[None, :]), axis=1) <= width)
    check("longitudinal correlation only at multiples of the spacing",
          only_at("longitudinal", np.arange(4.0)), f"occupied r/R_min {np.round(r[rows['longitudinal'] > 0], 3)}")
    planar = np.unique(np.sqrt(np.add.outer(np.arange(4.0) ** 2, np.arange(4.0) ** 2)).ravel())
    check("transverse correlation only at planar lattice distances", only_at("transverse", planar))

    rng = np.random.default_rng(7)
    q = rng.normal(size=(len(grid), 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    dump = os.path.join(work, "random.dump")
    write_dump(dump, grid, q, 6 * 1.02)
    s, rows = run(dump)
    # matching each particle's axes to the reference axes biases S up: random cubes give about 0.5
    # (the paper's orientationally disordered octahedra: ~0.6), far from the aligned 1
    check("random orientations: S well below 1", s < 0.65, f"S = {s:.4f}")
    check("random orientations: F above -1", np.nanmin(rows["F"]) > -0.999, f"min F = {np.nanmin(rows['F']):.4f}")
    data = os.path.join(work, "random.data")
    write_data(data, grid, q, 6 * 1.02)
    s_data, rows_data = run(data)
    same = all(np.allclose(rows[c], rows_data[c], rtol=1e-12, atol=1e-12, equal_nan=True) for c in rows.dtype.names)
    check("a write_data file gives the dump's S and table", abs(s_data - s) < 1e-6 and same, f"S {s_data:.15f} against {s:.15f}")

finish()
