#!/usr/bin/env bash
# Relaxation accuracy against time: CSV of etol, final energy, torque-inclusive force norm,
# CG iterations and seconds, one line per tolerance.  usage: bench/etol_sweep.sh > etol.csv
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
cd "$work"
echo "etol,energy,fnorm,iterations,seconds"
for etol in 1e-3 1e-4 1e-5 1e-6 1e-7 1e-8 1e-9 1e-10 1e-11 1e-12; do
  "$root/build/lmp" -in "$root/bench/in.etol_sweep" -var root "$root" -var etol $etol -log log -screen none
  line=$(grep '^SWEEP' log)
  iterations=$(grep -A8 'Minimization stats' log | awk '/Iterations, force evaluations/ {print $5}')
  seconds=$(grep '^Loop time' log | tail -1 | awk '{print $4}')
  echo "$etol,$(echo "$line" | awk '{print $3}'),$(echo "$line" | awk '{print $4}'),$iterations,$seconds"
done
rm -rf "$work"
