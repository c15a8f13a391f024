#!/usr/bin/env bash
# The overlap kernel against the qhull oracle and its work floor (F1, F2 of bench_overlap), per
# solid and regime, in one run: benchmarks interleaved at random, the fastest of REPS repetitions
# kept. Prints the two kernel tables of bench/README.md.   bench/floor.sh      REPS=15 by default
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
"${BENCH_OVERLAP:-$here/../build/bench/bench_overlap}" --benchmark_filter='^(kernel|qhull_oracle|floor_f1|floor_f2)/' \
  --benchmark_repetitions="${REPS:-15}" --benchmark_min_time=0.1 --benchmark_enable_random_interleaving=true \
  --benchmark_format=csv 2>/dev/null | /usr/bin/python3 "$here/floor_table.py"
