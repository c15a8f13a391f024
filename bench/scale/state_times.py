#!/usr/bin/python3
"""Where a jam run's time goes, state by state, from its LAMMPS logs (the parts in the order they ran).
Each "jam step K" line of fix jam closes a state; the loop times of the minimizations since the
previous one (the relaxation and, in expansion, the shear-modulus probes) are that state's, as are
their force evaluations and the Pair section's time (the force evaluations' share of the loop; its
average over the ranks times the rank count is the CPU time of the pair computation). Iterations and
evaluations are the relaxation's, as in fix jam's CSV; the pair time per evaluation counts every
evaluation of the state's minimizations.
A part that was killed loses the end of its log with LAMMPS's buffer. Loop times left at the end of
a part without their "jam step" line are the state's that the next part closes first, when the state
before that one is closed (the kill fell between a relaxation and its jam line), or else that
preceding state's, whose jam line was lost (its phi, E and stop are then unknown, printed as -). A
relaxation killed midway leaves no loop-time line: when the next part resumes it from a restart file
written inside it (read_restart of an *inside* file), that state is marked *resumed*, its time before
the restart in no log.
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
READ_INSIDE = re.compile(r"^read_restart\s+\S*inside")


class Minimizations:
    """Loop time, pair time and [iterations, evaluations] of the minimizations since a jam line (a
    loop-time line opens one with its step count; the statistics after it give its evaluations)."""

    def __init__(self):
        self.loop_s, self.pair_s, self.runs = 0.0, 0.0, []

    def __bool__(self):
        return bool(self.runs)

    def copy(self):
        other = Minimizations()
        other.loop_s, other.pair_s, other.runs = self.loop_s, self.pair_s, [list(r) for r in self.runs]
        return other


def state(step, stage, phi, energy, stop, iterations, evaluations, done, atoms, procs, resumed):
    return {"step": step, "stage": stage, "phi": phi, "energy": energy, "iterations": iterations,
            "evaluations": evaluations, "stop": stop, "loop_s": done.loop_s, "pair_s": done.pair_s,
            "all_evaluations": sum(e for _, e in done.runs), "atoms": atoms, "procs": procs, "resumed": resumed}


def states(logs):
    """One dict per state closed in the logs: step, stage, phi, energy, iterations, evaluations (the
    relaxation's), stop, loop_s, pair_s, all_evaluations (every minimization's), atoms, procs, resumed;
    phi, energy and stop are None for a state whose jam line was lost."""
    out, atoms, procs = [], 0, 1
    since = Minimizations()    # since the last jam line, over the parts
    for log in logs:
        carried = since.copy() if since else None    # the previous part's unclosed minimizations
        own, resumed = Minimizations(), False        # since the last jam line, this part's alone
        for line in open(log, errors="replace"):
            m = LOOP.match(line)
            if m:
                atoms, procs = int(m.group(4)), int(m.group(2))
                for done in (since, own):
                    done.loop_s += float(m.group(1))
                    done.runs.append([int(m.group(3)), 0])
                continue
            m = PAIR.match(line)
            if m:
                for done in (since, own):
                    done.pair_s += float(m.group(1)) * procs
                continue
            m = EVALS.search(line)
            if m:
                for done in (since, own):
                    if done:
                        done.runs[-1] = [int(m.group(1)), int(m.group(2))]
                continue
            if READ_INSIDE.match(line):
                resumed = True
                continue
            m = JAM.match(line)
            if not m:
                continue
            step = int(m.group(1))
            done = since    # with a relaxation that ended in the previous part, its jam line lost and
            # the relaxation redone from the restart file, both parts' time is this state's
            if carried and out and out[-1]["step"] == step - 2:
                # the state before this one ended in the previous part, its jam line lost
                out.append(state(step - 1, out[-1]["stage"], None, None, None, *carried.runs[0], carried,
                                 atoms, procs, False))
                done = own
            out.append(state(step, m.group(2), float(m.group(3)), float(m.group(4)), m.group(7), int(m.group(5)),
                             int(m.group(6)), done, atoms, procs, resumed))
            since, own, carried, resumed = Minimizations(), Minimizations(), None, False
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
            phi, energy = ("-", "-") if r["phi"] is None else (f"{r['phi']:.4f}", f"{r['energy']:.3e}")
            stop = (r["stop"] or "-") + (" (resumed)" if r["resumed"] else "")
            print(f"| {r['step']} | {r['stage']} | {phi} | {energy} | {r['iterations']} | "
                  f"{r['evaluations']} | {r['loop_s']:.1f} | {per:.2f} | {pair:.2f} | {stop} |")
        print()
    print(summary(rows))
    resumed = [r["step"] for r in rows if r["resumed"]]
    if resumed:
        print(f"\nresumed from inside (their time before the restart is in no log): states {resumed}")


if __name__ == "__main__":
    main(sys.argv[1:])
