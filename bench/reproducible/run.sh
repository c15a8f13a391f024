#!/usr/bin/env bash
# in.cost for newton on / off and reproducible no / yes, ROUNDS rounds alternated, on RANKS ranks;
# prints per setting the fastest FIRE and Newton loop times and the energies they ended at.
#   bench/reproducible/run.sh [RANKS] [ROUNDS]     (defaults 1 and 2)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
ranks=${1:-1} rounds=${2:-2}
lmp=${LMP:-$here/../../build/lmp}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OPENBLAS_NUM_THREADS=1
cd "$here"
work=$(mktemp -d)
for round in $(seq "$rounds"); do
  for setting in "on no" "off no" "off yes"; do
    set -- $setting
    mpirun --oversubscribe -np "$ranks" "$lmp" -in in.cost -var newton "$1" -var reproducible "$2" -screen none \
      -log "$work/log.$1.$2.$round"
  done
done
/usr/bin/python3 - "$work" "$rounds" <<'PY'
import re, sys
work, rounds = sys.argv[1], int(sys.argv[2])
print("| newton | reproducible | 60 FIRE iterations (s) | 4 Newton iterations (s) | energy after FIRE | after Newton |")
print("|---|---|---:|---:|---|---|")
for newton, repro in (("on", "no"), ("off", "no"), ("off", "yes")):
    fire, newt, ef, en = [], [], set(), set()
    for r in range(1, rounds + 1):
        text = open(f"{work}/log.{newton}.{repro}.{r}").read()
        loops = [float(x) for x in re.findall(r"Loop time of ([0-9.eE+-]+) on", text)]
        fire.append(loops[0]); newt.append(loops[1])
        ef.add(re.search(r"^FIRE_ENERGY (\S+)", text, re.M).group(1)); en.add(re.search(r"^NEWTON_ENERGY (\S+)", text, re.M).group(1))
    print(f"| {newton} | {repro} | {min(fire):.2f} | {min(newt):.2f} | {' / '.join(sorted(ef))} | {' / '.join(sorted(en))} |")
PY
rm -rf "$work"
