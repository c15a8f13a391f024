#!/usr/bin/python3
"""The two-particle scene (examples/two) through LAMMPS's Python module: the energy with m = 1 and
Y = 1 is the overlap volume, here the tip of a tetrahedron cut 0.1 below its vertex, known in closed
form; orientations reach numpy through extract_atom("quat").
usage: test_two_particles.py REPO"""
import math
import os
import sys

import numpy as np
from lammps import lammps

repo = sys.argv[1]
os.chdir(os.path.join(repo, "examples", "two"))
lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
assert "POLYHEDRON" in lmp.installed_packages, lmp.installed_packages
lmp.file("in.two")

# tetrahedron of unit volume: edge a with a^3 / (6 sqrt 2) = 1, circumradius R = a sqrt(6) / 4; the
# tip cut at height h below the vertex is a similar tetrahedron of height h, scale h / (4 R / 3)
a = (6.0 * math.sqrt(2.0)) ** (1.0 / 3.0)
R = a * math.sqrt(6.0) / 4.0
expected = (0.1 / (4.0 * R / 3.0)) ** 3
energy = lmp.get_thermo("pe")
assert abs(energy - expected) <= 1e-12 * expected, (energy, expected)

quat = lmp.numpy.extract_atom("quat")
assert quat.shape == (2, 4), quat.shape
assert np.allclose(np.linalg.norm(quat, axis=1), 1.0, atol=1e-15)
quat[0] = [0.0, 0.0, 0.0, 1.0]          # numpy writes straight into LAMMPS's array
lmp.command("run 0 post no")
assert lmp.numpy.extract_atom("quat")[0, 3] == 1.0
print(f"python: two-particle energy {energy:.15g} (closed form {expected:.15g}); quat shape {quat.shape}")
lmp.close()
