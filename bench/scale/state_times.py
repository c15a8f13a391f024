#!/usr/bin/python3
"""Where a jam run's time goes, state by state, from its LAMMPS logs (the parts in the order they ran).
Each "jam step K" line of fix jam closes a state; the loop times of the minimizations since the
previous one (the relaxation, split over two parts when resumed from inside, and in expansion the
shear-modulus probes) are that state's, as are their force evaluations and the Pair section's time
(the force evaluations' share of the loop; its average over the ranks times the rank count is the
CPU time of the pair computation). Iterations and evaluations are the relaxation's, as in fix jam's
CSV; the pair time per evaluation counts every evaluation of the state's minimizations.
  bench/scale/state_times.py [--rows] LOG...
prints per stage: states, loop time, iterations, force evaluations, the Pair share, and the Pair time
CPU time per force evaluation and particle; with --rows also one line per state.
"""
import re
import sys

JAM = re.compile(r"^jam step (\d+) (\w+): phi (\S+) E (\S+) .*? iterations (\d+) evaluations (\d+) .*? stop (\w+)")
LOOP = re.compile(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms")
PAIR = re.compile(r"^Pair\s+\|\s+\S+\s+\|\s+(\S+)")
EVALS = re.compile(r"Iterations, force evaluations = (\d+) (\d+)")


def states(logs):
    """One dict per state closed in the logs: step, stage, phi, energy, iterations, evaluations (the
    relaxation's), stop, loop_s, pair_s, all_evaluations (every minimization's), atoms, procs."""
    out, loop, pair, evaluations, atoms, procs = [], 0.0, 0.0, 0, 0, 1
    for log in logs:
        for line in open(log, errors="replace"):
            m = LOOP.match(line)
            if m:
                loop += float(m.group(1))
                atoms, procs = int(m.group(4)), int(m.group(2))
                continue
            m = PAIR.match(line)
            if m:
                pair += float(m.group(1)) * procs
                continue
            m = EVALS.search(line)
            if m:
                evaluations += int(m.group(2))
                continue
            m = JAM.match(line)
            if m:
                out.append({"step": int(m.group(1)), "stage": m.group(2), "phi": float(m.group(3)),
                            "energy": float(m.group(4)), "iterations": int(m.group(5)),
                            "evaluations": int(m.group(6)), "stop": m.group(7), "loop_s": loop, "pair_s": pair,
                            "all_evaluations": evaluations, "atoms": atoms, "procs": procs})
                loop, pair, evaluations = 0.0, 0.0, 0
    return out


def summary(rows):
    lines = ["| stage | states | loop time | iterations | force evaluations | Pair share | Pair CPU us per evaluation and particle |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    for stage in ("consolidate", "expand", "all"):
        chosen = [r for r in rows if stage in ("all", r["stage"])]
        if not chosen:
            continue
        loop = sum(r["loop_s"] for r in chosen)
        pair = sum(r["pair_s"] for r in chosen)
        evaluations = sum(r["evaluations"] for r in chosen)
        every = sum(r["all_evaluations"] for r in chosen)
        per = 1e6 * pair / (every * chosen[-1]["atoms"]) if every else float("nan")
        lines.append(f"| {stage} | {len(chosen)} | {loop / 60:.1f} min | {sum(r['iterations'] for r in chosen)} | "
                     f"{evaluations} | {pair / (loop * chosen[-1]['procs']):.1%} | {per:.2f} |")
    return "\n".join(lines)


def main(argv):
    rows_too = "--rows" in argv
    logs = [a for a in argv if a != "--rows"]
    rows = states(logs)
    if rows_too:
        print("| step | stage | phi | E/N | iterations | evaluations | loop s | s per iteration | pair CPU us per evaluation and particle | stop |")
        print("|---:|---|---:|---:|---:|---:|---:|---:|---:|---|")
        for r in rows:
            per = r["loop_s"] / r["iterations"] if r["iterations"] else 0.0
            pair = 1e6 * r["pair_s"] / (r["all_evaluations"] * r["atoms"]) if r["all_evaluations"] else 0.0
            print(f"| {r['step']} | {r['stage']} | {r['phi']:.4f} | {r['energy']:.3e} | {r['iterations']} | "
                  f"{r['evaluations']} | {r['loop_s']:.1f} | {per:.2f} | {pair:.2f} | {r['stop']} |")
        print()
    print(summary(rows))


if __name__ == "__main__":
    main(sys.argv[1:])
