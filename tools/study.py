#!/usr/bin/python3
"""Ensemble study of the jamming protocol (Smith, Alam & Fisher 2010, Sec. III-IV): random starts
of the five Platonic solids run with fix jam, one LAMMPS process per start, resumable; then the
tables, figures and summary.json of doc/study from the recorded raw results.

usage: tools/study.py run MODE [--out DIR] [--jobs J] [--ranks R]
       tools/study.py report [--out DIR]
  MODE   quick (2 starts of tetrahedra and cubes, N = 25: the ctest), paper (11 starts x 5 solids
         at N = 25, target energies 1e-6 and 3.2e-8 for Fig. 3, 3 starts x 5 solids at N = 100, 11
         starts of a truncated tetrahedron and of a 1 x 1 x 2 cuboid at N = 25) or full (paper and
         3 starts x 5 solids at N = 400)
  DIR    default doc/study: raw/ gets one NAME.json (settings, seeds, LAMMPS version, wall time,
         fix jam's fits, structure) and NAME.csv (fix jam's states) per finished start, work/ the
         LAMMPS files of running ones (a killed start resumes from its newest restart file);
         finished starts are never run again
  J, R   J processes of R ranks each at a time (default 2 x 1: measured fastest on 2 cores)
Needs Debian's numpy, scipy and matplotlib (for report).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "tools"))
import study_report  # noqa: E402
import structure  # noqa: E402

SHAPES = ["tetrahedron", "octahedron", "dodecahedron", "icosahedron", "cube"]    # Table I's order
BEYOND = ["truncated_tetrahedron", "cuboid"]    # potentials/beyond.poly
LMP = os.path.join(REPO, "build", "lmp")
INPUT = os.path.join(REPO, "tools", "study", "in.study")


def start(shape, n, target, k, library="platonic.poly", settings=None, engine=None):
    """One random start; seeds depend on k only, so start k of N = 25 and of N = 100 differ in N
    alone. settings: in.study variables other than the defaults (the accuracy runs). engine: in.study
    variables that change how states are relaxed or probed, not the protocol (the N = 400 starts:
    the Krylov subproblem, no shear probes); such starts stay in the paper's tables."""
    settings, engine = settings or {}, engine or {}
    suffix = "".join(f"_{key}{value}" for key, value in sorted({**settings, **engine}.items()))
    return {"shape": shape, "library": library, "N": n, "E_t": target, "start": k,
            "seed_position": 100 + k, "seed_orientation": 200 + k, "settings": settings, "engine": engine,
            "name": f"{shape}_N{n}_Et{target:.1e}_s{k}{suffix}"}


# accuracy against time (issue 13, item 5): one parameter at a time off the paper's setting, 11
# tetrahedron starts each, without the G probes (they add time and can change the branch)
VARIANTS = [{}, {"etol": 1e-10}, {"etol": 1e-14}, {"strain": -0.072}, {"strain": -0.018}, {"gamma": 0.6},
            {"gamma": 0.15}, {"target": 1e-4}, {"target": 1e-6}, {"skin": 0.1}, {"skin": 1.0},
            {"trust": "sphere"}, {"trust": "diagonal"}]    # the trust region's shapes, both with today's build


def accuracy_start(variant, k):
    settings = dict((key, value) for key, value in variant.items() if key != "target")
    settings["modulus"] = "no"
    return start("tetrahedron", 25, variant.get("target", 3.2e-5), k, settings=settings)


GROUPS = {
    "quick": [start(s, 25, 3.2e-5, k) for s in ("tetrahedron", "cube") for k in (1, 2)],
    "ensemble25": [start(s, 25, 3.2e-5, k) for s in SHAPES for k in range(1, 12)],
    "target": [start(s, 25, t, 1) for s in SHAPES for t in (1e-6, 3.2e-8)],
    "size100": [start(s, 100, 3.2e-5, k) for s in SHAPES for k in (1, 2, 3)],
    # 7 min for 400 tetrahedra on 2 ranks with the Krylov subproblem (bench/README.md); the exact
    # one costs 3.3x per relaxation there, the shear probes 6 relaxations per expansion state.
    # Three starts per solid, the cheapest solids first (5 to 40 min per start on one core), so that
    # a run stopped early leaves the most solids with an interval
    "size400": [start(s, 400, 3.2e-5, k, engine={"subproblem": "krylov", "modulus": "no"})
                for k in (1, 2, 3) for s in ("icosahedron", "dodecahedron", "octahedron", "cube", "tetrahedron")]
    # five more cube starts: their nematic order spread too widely over three to say more (doc/study)
    + [start("cube", 400, 3.2e-5, k, engine={"subproblem": "krylov", "modulus": "no"}) for k in range(4, 9)],
    "beyond": [start(s, 25, 3.2e-5, k, "beyond.poly") for s in BEYOND for k in range(1, 12)],
    "accuracy": [accuracy_start(v, k) for k in range(1, 12) for v in VARIANTS],    # each start k side by side
}
MODES = {"quick": ["quick"], "paper": ["ensemble25", "target", "size100", "beyond", "accuracy"],
         "full": ["ensemble25", "target", "size100", "beyond", "accuracy", "size400"]}


def starts_of(mode):
    seen, runs = set(), []
    for group in MODES[mode]:
        for s in GROUPS[group]:
            if s["name"] not in seen:
                seen.add(s["name"])
                runs.append(s)
    return runs


def lammps_command(s, ranks):
    variables = {"shape": s["shape"], "N": s["N"], "target": s["E_t"], "name": s["name"], "poly": library(s),
                 "seed_position": s["seed_position"], "seed_orientation": s["seed_orientation"]}
    cmd = ["mpirun", "-np", str(ranks), LMP, "-in", INPUT, "-screen", "none", "-log", "log.lammps"]
    for key, value in list(variables.items()) + list(s.get("settings", {}).items()) + list(s.get("engine", {}).items()):
        cmd += ["-var", key, str(value)]
    return cmd


def lammps_version(log):
    with open(log) as f:
        match = re.match(r"LAMMPS \((.*)\)", f.readline())
    return match.group(1) if match else "unknown"


def library(s):
    return os.path.join(REPO, "potentials", s.get("library", "platonic.poly"))


def structure_of(dump, shape, poly):
    """App. E nematic order of the final state with the face normals as axes (a cube's 3, a
    dodecahedron's 6, a tetrahedron's 4 directions); g(r), F(r) and the correlations along and
    across the director in units of R_min (Figs. 9-11)."""
    vertices, faces = structure.read_shape(poly, shape)
    x, q, box = structure.read_last_snapshot(dump)
    normals = structure.face_normals(vertices, faces)
    rot = structure.rotation_matrices(q)
    s, director = structure.nematic_order(rot, structure.unique_directions(normals))
    r, g, angular, r_min = structure.rdf_and_angular(x, rot, normals, box, 40)
    longitudinal, transverse = structure.anisotropic_correlations(x, box, director, 40)
    rounded = lambda values: [None if v != v else round(float(v), 5) for v in values]
    return {"S": float(s), "director": [float(v) for v in director], "R_min": float(r_min),
            "r_over_R_min": rounded(r), "g": rounded(g), "F": rounded(angular),
            "longitudinal": rounded(longitudinal), "transverse": rounded(transverse)}


def compact_csv(source, target):
    """fix jam's CSV with 10 significant digits (the raw results are committed)."""
    with open(source) as f, open(target + ".tmp", "w") as out:
        out.write(f.readline())
        for line in f:
            out.write(",".join(compact(v) for v in line.rstrip("\n").split(",")) + "\n")
    os.replace(target + ".tmp", target)


def compact(value):
    try:
        return value if re.fullmatch(r"-?\d+", value) else f"{float(value):.10g}"
    except ValueError:
        return value


def record(s, work, raw, wall, ranks):
    name = s["name"]
    compact_csv(os.path.join(work, f"jam_{name}.csv"), os.path.join(raw, f"{name}.csv"))
    with open(os.path.join(work, f"jam_{name}.json")) as f:
        jam = json.load(f)
    result = dict(s, ranks=ranks, wall_s=round(wall, 2), lammps=lammps_version(os.path.join(work, "log.lammps")),
                  input="tools/study/in.study", jam=jam,
                  structure=structure_of(os.path.join(work, f"dump.jam_{name}"), s["shape"], library(s)))
    path = os.path.join(raw, f"{name}.json")
    with open(path + ".tmp", "w") as f:
        json.dump(result, f, indent=1)
    os.replace(path + ".tmp", path)    # the record is the mark of a finished start
    return result


def run(mode, out, jobs, ranks):
    raw, work = os.path.join(out, "raw"), os.path.join(out, "work")
    os.makedirs(raw, exist_ok=True)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_NUM_THREADS="1")
    todo = [s for s in starts_of(mode) if not os.path.exists(os.path.join(raw, s["name"] + ".json"))]
    total, done, failed, running = len(todo), 0, 0, []
    print(f"{mode}: {len(starts_of(mode)) - total} starts recorded, {total} to run, {jobs} x {ranks} rank(s)", flush=True)
    began = time.time()
    while todo or running:
        while todo and len(running) < jobs:
            s = todo.pop(0)
            directory = os.path.join(work, s["name"])
            os.makedirs(directory, exist_ok=True)
            # a killed start goes on from its restart file; its wall time is then that of the rest only
            s = dict(s, resumed=os.path.exists(os.path.join(directory, f"jam_{s['name']}.restart")))
            process = subprocess.Popen(lammps_command(s, ranks), cwd=directory, env=env,
                                       stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
            running.append((s, directory, process, time.time()))
        time.sleep(0.2)
        for item in [r for r in running if r[2].poll() is not None]:
            running.remove(item)
            s, directory, process, t0 = item
            done += 1
            if process.returncode != 0:
                failed += 1
                print(f"[{done}/{total}] {s['name']}: LAMMPS failed (exit {process.returncode}), "
                      f"see {directory}/log.lammps", flush=True)
                continue
            r = record(s, directory, raw, time.time() - t0, ranks)
            print(f"[{done}/{total}] {s['name']}: phi_J {study_report.value(r['jam']['phi_J'])} "
                  f"beta {study_report.value(r['jam']['beta'])} S {r['structure']['S']:.5f} "
                  f"({r['wall_s']:.1f} s)", flush=True)
    print(f"{mode}: {done - failed} starts run in {time.time() - began:.0f} s, {failed} failed", flush=True)
    return 1 if failed else 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("command", choices=("run", "report"))
    p.add_argument("mode", nargs="?", choices=tuple(MODES), default="paper")
    p.add_argument("--out", default=os.path.join(REPO, "doc", "study"))
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--ranks", type=int, default=1)
    a = p.parse_args()
    if a.command == "run":
        sys.exit(run(a.mode, a.out, a.jobs, a.ranks))
    study_report.report(a.out, library)


if __name__ == "__main__":
    main()
