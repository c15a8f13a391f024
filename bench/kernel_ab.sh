#!/usr/bin/env bash
# The working tree's overlap kernel against the one of git revision REV (default HEAD), timed in
# one process on the same poses, benchmarks interleaved at random, the fastest of REPS repetitions
# kept (on a shared machine the minimum is what the load leaves alone). Prints a markdown table.
#   bench/kernel_ab.sh [REV]      REPS=15, MIN_TIME=0.1 (seconds per repetition) by default
#   DIFF=1 bench/kernel_ab.sh REV  instead: how far the two kernels' answers are apart (ab_diff.cpp)
#   CURRENT_FLAGS="-fno-math-errno" bench/kernel_ab.sh HEAD   compiler flags for the working tree's kernel only
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
rev=${1:-HEAD}
reps=${REPS:-15}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/baseline"
for f in polyhedron_overlap.h polyhedron_overlap.cpp polyhedron_shape.h polyhedron_shape.cpp polyhedron_rotation.h; do
  git -C "$repo" show "$rev:src/POLYHEDRON/$f" > "$work/baseline/$f"
done
flags=(-O3 -DNDEBUG -std=c++17 -I/usr/include/eigen3 -I"$repo/bench/kernel_ab")
build_kernel() {    # namespace source-dir [extra flags]
  for f in polyhedron_overlap polyhedron_shape; do
    g++ "${flags[@]}" ${3:-} -DPolyGeom=PolyGeom_$1 -I"$2" -c "$2/$f.cpp" -o "$work/$1_$f.o"
  done
  g++ "${flags[@]}" -DPolyGeom=PolyGeom_$1 -DKERNEL_NS=$1 -I"$2" -c "$repo/bench/kernel_ab/adapter.cpp" -o "$work/$1_adapter.o"
}
build_kernel current "$repo/src/POLYHEDRON" "${CURRENT_FLAGS:-}"
build_kernel baseline "$work/baseline"
if [ -n "${DIFF:-}" ]; then    # the two kernels' answers compared instead of their times
  g++ "${flags[@]}" -DSHAPE_LIBRARY="\"$repo/potentials/platonic.poly\"" -c "$repo/bench/kernel_ab/ab_diff.cpp" -o "$work/ab_diff.o"
  g++ "$work"/{current,baseline}_*.o "$work/ab_diff.o" -o "$work/ab_diff"
  "$work/ab_diff"
  exit
fi
g++ "${flags[@]}" -DSHAPE_LIBRARY="\"$repo/potentials/platonic.poly\"" -DEXAMPLES_DIR="\"$repo/examples/jam\"" \
  -c "$repo/bench/kernel_ab/ab_bench.cpp" -o "$work/ab_bench.o"
g++ "$work"/*.o -lbenchmark -lpthread -o "$work/ab_bench"
"$work/ab_bench" --benchmark_repetitions="$reps" --benchmark_min_time="${MIN_TIME:-0.1}" --benchmark_enable_random_interleaving=true \
  --benchmark_format=csv 2>/dev/null | /usr/bin/python3 "$repo/bench/floor_table.py" --ab "$rev"
