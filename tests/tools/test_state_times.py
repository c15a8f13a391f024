#!/usr/bin/python3
"""Checks of bench/scale/state_times.py against what fix jam wrote itself: on each example's reference
log, one state per CSV row with the CSV's step, stage, iterations and evaluations, the loop times adding
up to the log's own, the shear probes' evaluations counted where fix jam probes; the same states when the
log is cut in two inside a relaxation, as a run resumed from inside one leaves it, and when a part lost
a state's jam line with the log's buffer. usage: test_state_times.py REPO_ROOT"""
import csv
import glob
import importlib.util
import os
import re
import sys
import tempfile

from checks import check, finish    # tests/tools/checks.py, beside this script

root = sys.argv[1]
spec = importlib.util.spec_from_file_location("state_times", os.path.join(root, "bench", "scale", "state_times.py"))
state_times = importlib.util.module_from_spec(spec)
spec.loader.exec_module(state_times)


def loop_total(lines):
    return sum(float(m.group(1)) for m in map(state_times.LOOP.match, lines) if m)


examples = os.path.join(root, "examples", "jam")
for log in sorted(glob.glob(os.path.join(examples, "log.*.jam_*"))):
    name = re.search(r"jam_(\w+)\.", os.path.basename(log)).group(1)
    rows = list(csv.DictReader(open(os.path.join(examples, f"jam_{name}.csv"))))
    states = state_times.states([log])
    check(f"{name}: one state per CSV row", len(states) == len(rows), f"{len(states)} states, {len(rows)} rows")
    same = all(s["step"] == int(r["step"]) and s["stage"] == r["stage"] and s["iterations"] == int(r["iterations"])
               and s["evaluations"] == int(r["evaluations"]) for s, r in zip(states, rows))
    check(f"{name}: steps, stages, iterations and evaluations are the CSV's", same)
    lines = open(log, errors="replace").read().splitlines(keepends=True)
    closes = [i for i, line in enumerate(lines) if state_times.JAM.match(line)]
    total = loop_total(lines[:closes[-1]])    # what ran after the last state (write_data, ...) is no state's
    check(f"{name}: loop times add up to the log's", abs(sum(s["loop_s"] for s in states) - total) <= 1e-9 * total,
          f"{total:.3f} s")
    check(f"{name}: the pair computation is a share of the loop",
          all(0.0 <= s["pair_s"] <= s["loop_s"] * s["procs"] + 1e-6 for s in states))
    probed = [s["stage"] == "expand" and r["equilibrium"] == "1" for s, r in zip(states, rows)]
    check(f"{name}: every evaluation counted, the shear probes' of expansion states in equilibrium too",
          all(s["all_evaluations"] > s["evaluations"] if p else s["all_evaluations"] == s["evaluations"]
              for s, p in zip(states, probed)), f"{sum(probed)} probed")

    # cut after the first loop-time line of the relaxation of the longest state that is not the first
    longest = max(range(1, len(states)), key=lambda k: states[k]["iterations"])
    cut = next(i for i in range(closes[longest - 1] + 1, closes[longest]) if state_times.LOOP.match(lines[i])) + 1
    with tempfile.TemporaryDirectory() as tmp:
        parts = [os.path.join(tmp, "part1"), os.path.join(tmp, "part2")]
        open(parts[0], "w").writelines(lines[:cut])
        open(parts[1], "w").writelines(lines[cut:])
        split = state_times.states(parts)
    check(f"{name}: a log cut inside a relaxation gives the same states",
          [(s["step"], s["evaluations"], round(s["loop_s"], 9)) for s in split]
          == [(s["step"], s["evaluations"], round(s["loop_s"], 9)) for s in states])

    # a part killed after that state's relaxation, its jam line lost with the log's buffer, and the
    # next part resumed from inside the next state's relaxation: the lost line's state keeps its own
    # time and counts, and only the next state is marked resumed
    def key(s):
        return (s["step"], s["iterations"], s["evaluations"], s["all_evaluations"], round(s["loop_s"], 9))

    longest = max(range(1, len(states) - 1), key=lambda k: states[k]["iterations"])    # one follows it
    with tempfile.TemporaryDirectory() as tmp:
        parts = [os.path.join(tmp, "part1"), os.path.join(tmp, "part2")]
        open(parts[0], "w").writelines(lines[:closes[longest]])
        open(parts[1], "w").writelines(["read_restart    jam.inside.a.restart\n"] + lines[closes[longest] + 1:])
        lost = state_times.states(parts)
    check(f"{name}: a state whose jam line was lost keeps its time, iterations and evaluations",
          [key(s) for s in lost] == [key(s) for s in states], f"state {states[longest]['step']}")
    check(f"{name}: that state's phi, energy and stop are unknown, the others' as logged",
          all((s["phi"] is None) == (k == longest) and (k == longest or s["phi"] == t["phi"])
              for k, (s, t) in enumerate(zip(lost, states))))
    check(f"{name}: the state resumed from an inside restart, and only it, is marked resumed",
          [k for k, s in enumerate(lost) if s["resumed"]] == [longest + 1])

summary = state_times.summary(state_times.states(sorted(glob.glob(os.path.join(examples, "log.*.jam_tetra*")))))
check("summary has a row per stage and one for all", all(f"| {s} |" in summary for s in ("consolidate", "expand", "all")))
finish()
