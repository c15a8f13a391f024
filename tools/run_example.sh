#!/usr/bin/env bash
# README command 1: set up (first time only) and run the main example under mpirun on 2 ranks.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
"$repo/tools/setup.sh"
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$repo/examples/jam"
mpirun -np 2 ../../build/lmp -in in.jam_tetra
