#!/usr/bin/python3
"""Structure of a packing from a LAMMPS dump of POLYHEDRON particles (paper Sec. III C, App. E):
radial distribution function g(r), face-face angular correlation F(r) and the nematic order
parameter S with its director.

usage: tools/structure.py DUMP SHAPES.poly SHAPE [--axes faces|vertices] [--bins N] [--out PREFIX]
  DUMP    dump custom with columns id type x y z and the quaternion w i j k, named quatw quati quatj
          quatk (as the examples write them, for OVITO) or c_q[1..4] (compute property/atom q)
          (the last snapshot is used), or a write_data file of atom style polyhedron (orthogonal
          box); one shape for all particles
  --axes  direction vectors for S: face normals (cubes) or vertex directions (octahedra)
Writes PREFIX_rdf.csv (r/R_min, g, F, and the longitudinal and transverse correlations along the
director, Fig. 10) and prints S and the director. Needs Debian's numpy.
"""
import argparse
import sys

import numpy as np


def read_shape(path, name):
    """Vertices (centred on the vertex mean is not enough: the caller only needs directions) and
    faces of one shape from a POLYHEDRON shape library."""
    words = [line.split("#")[0].split() for line in open(path)]
    words = [w for w in words if w]
    k = 0
    while k < len(words):
        if words[k][0] == "shape" and words[k][1] == name:
            nv = int(words[k + 1][1])
            vertices = np.array([[float(x) for x in w[:3]] for w in words[k + 2:k + 2 + nv]])
            nf = int(words[k + 2 + nv][1])
            faces = [[int(i) for i in w[1:1 + int(w[0])]] for w in words[k + 3 + nv:k + 3 + nv + nf]]
            return vertices - vertices.mean(axis=0), faces
        k += 1
    raise SystemExit(f"shape {name} not found in {path}")


def face_normals(vertices, faces):
    normals = []
    for f in faces:
        p = vertices[f]
        n = np.zeros(3)
        for a, b in zip(p, np.roll(p, -1, axis=0)):
            n += np.cross(a, b)
        normals.append(n / np.linalg.norm(n))
    return np.array(normals)


def read_data_file(lines, path):
    """Positions, unit quaternions and box lengths from a write_data file of atom style polyhedron
    (Atoms lines: id type x y z qw qi qj qk [ix iy iz])."""
    box = {}
    for line in lines:
        w = line.split()
        if len(w) == 4 and w[2][1:] == "lo" and w[3][1:] == "hi" and w[2][0] in "xyz":
            box[w[2][0]] = float(w[1]) - float(w[0])
        if w[-3:] == ["xy", "xz", "yz"]:
            sys.exit(f"{path}: a triclinic box is not supported")
    header = next((i for i, line in enumerate(lines) if line.split()[:1] == ["Atoms"]), None)
    if header is None or "polyhedron" not in lines[header]:
        sys.exit(f"{path}: no 'Atoms # polyhedron' section")
    rows = []
    for line in lines[header + 1:]:
        w = line.split()
        if not w:
            if rows:
                break
            continue
        rows.append([float(v) for v in w[:1] + w[2:9]])
    data = np.array(rows)
    data = data[np.argsort(data[:, 0])][:, 1:]    # in id order, as a dump is read
    q = data[:, 3:7]
    return data[:, :3], q / np.linalg.norm(q, axis=1)[:, None], np.array([box[d] for d in "xyz"])


def read_last_snapshot(path):
    lines = open(path).read().split("\n")
    if not any(line.startswith("ITEM: TIMESTEP") for line in lines[:2]):
        return read_data_file(lines, path)
    starts = [i for i, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")]
    block = lines[starts[-1]:]
    n = int(block[3])
    box = np.array([[float(x) for x in block[5 + d].split()[:2]] for d in range(3)])
    columns = block[8].split()[2:]
    data = np.array([[float(x) for x in line.split()] for line in block[9:9 + n]])
    col = {c: i for i, c in enumerate(columns)}
    if "id" in col:    # S takes its reference axes from the first particle: the same one in every file
        data = data[np.argsort(data[:, col["id"]])]
    x = data[:, [col["x"], col["y"], col["z"]]]
    names = ["quatw", "quati", "quatj", "quatk"] if "quatw" in col else ["c_q[1]", "c_q[2]", "c_q[3]", "c_q[4]"]
    missing = [n for n in names if n not in col]
    if missing:
        sys.exit(f"{path}: no quaternion columns (quatw quati quatj quatk or c_q[1..4]) in the dump")
    q = data[:, [col[n] for n in names]]
    return x, q / np.linalg.norm(q, axis=1)[:, None], box[:, 1] - box[:, 0]


def rotation_matrices(q):
    w, i, j, k = q.T
    return np.stack([
        np.stack([1 - 2 * (j * j + k * k), 2 * (i * j - w * k), 2 * (i * k + w * j)], -1),
        np.stack([2 * (i * j + w * k), 1 - 2 * (i * i + k * k), 2 * (j * k - w * i)], -1),
        np.stack([2 * (i * k - w * j), 2 * (j * k + w * i), 1 - 2 * (i * i + j * j)], -1)], -2)


def pair_separations(x, box):
    d = x[None, :, :] - x[:, None, :]
    d -= box * np.round(d / box)    # minimum image
    return np.linalg.norm(d, axis=-1)


def rdf_and_angular(x, rot, normals, box, bins):
    n = len(x)
    r = pair_separations(x, box)
    iu = np.triu_indices(n, 1)
    dist = r[iu]
    r_min = dist.min()
    r_max = 0.5 * box.min()
    edges = np.linspace(0, r_max, bins + 1)
    counts, _ = np.histogram(dist, edges)
    shell = 4.0 / 3.0 * np.pi * (edges[1:] ** 3 - edges[:-1] ** 3)
    g = 2.0 * counts / (n * shell * n / np.prod(box))
    world = np.einsum("pab,fb->pfa", rot, normals)    # face normals in space, per particle
    f_ql = np.array([np.min(world[a] @ world[b].T) for a, b in zip(*iu)])
    which = np.digitize(dist, edges) - 1
    angular = np.array([f_ql[which == k].mean() if np.any(which == k) else np.nan for k in range(bins)])
    centres = 0.5 * (edges[1:] + edges[:-1])
    return centres / r_min, g, angular, r_min


def anisotropic_correlations(x, box, director, bins):
    """Fig. 10: pair separations projected on the director (longitudinal) and on the plane normal
    to it (transverse), histogrammed in units of R_min up to half the box, each divided by its
    mean over the bins (the paper plots them relative to their means)."""
    n = len(x)
    d = x[None, :, :] - x[:, None, :]
    d -= box * np.round(d / box)
    d = d[np.triu_indices(n, 1)]
    along = np.abs(d @ director)
    across = np.linalg.norm(d - np.outer(d @ director, director), axis=1)
    edges = np.linspace(0, 0.5 * box.min(), bins + 1)
    out = []
    for values in (along, across):
        counts = np.histogram(values, edges)[0].astype(float)
        out.append(counts / counts.mean() if counts.mean() > 0 else counts)
    return out


def nematic_order(rot, axes):
    """Appendix E: match each particle's axes to a reference particle's, one nematic tensor per
    matched axis set, S = largest eigenvalue over the sets, director = its eigenvector."""
    world = np.einsum("pab,kb->pka", rot, axes)
    reference = world[0]
    best_s, director = -1.0, None
    sets = [[] for _ in reference]
    for particle in world:
        overlap = np.abs(reference @ particle.T)    # reference axis x particle axis
        for k in range(len(reference)):
            sets[k].append(particle[np.argmax(overlap[k])])
    for vectors in sets:
        u = np.array(vectors)
        q = 1.5 * (u.T @ u) / len(u) - 0.5 * np.eye(3)
        values, vectors_ = np.linalg.eigh(q)
        if values[-1] > best_s:
            best_s, director = values[-1], vectors_[:, -1]
    return best_s, director


def unique_directions(vectors):
    """Directions up to sign (a cube's 6 face normals give 3 axes)."""
    kept = []
    for v in vectors / np.linalg.norm(vectors, axis=1)[:, None]:
        if all(abs(abs(v @ k) - 1.0) > 1e-6 for k in kept):
            kept.append(v)
    return np.array(kept)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dump")
    p.add_argument("shapes")
    p.add_argument("shape")
    p.add_argument("--axes", choices=("faces", "vertices"), default="faces")
    p.add_argument("--bins", type=int, default=40)
    p.add_argument("--out", default=None)
    a = p.parse_args()
    vertices, faces = read_shape(a.shapes, a.shape)
    normals = face_normals(vertices, faces)
    x, q, box = read_last_snapshot(a.dump)
    rot = rotation_matrices(q)
    r, g, angular, r_min = rdf_and_angular(x, rot, normals, box, a.bins)
    axes = unique_directions(normals if a.axes == "faces" else vertices)
    s, director = nematic_order(rot, axes)
    longitudinal, transverse = anisotropic_correlations(x, box, director, a.bins)
    out = a.out or a.dump
    with open(out + "_rdf.csv", "w") as f:
        f.write("r_over_rmin,g,F,longitudinal,transverse\n")
        for row in zip(r, g, angular, longitudinal, transverse):
            f.write(",".join(f"{v:.8g}" for v in row) + "\n")
    print(f"R_min {r_min:.6g}  nematic S {s:.6f}  director {director[0]:.4f} {director[1]:.4f} {director[2]:.4f}")
    print(f"wrote {out}_rdf.csv")


if __name__ == "__main__":
    main()
