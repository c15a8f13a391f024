#!/usr/bin/env bash
# Runs the five jamming examples on 2 ranks and keeps their logs as reference logs.
set -euo pipefail
cd "$(dirname "$0")"
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for name in tetra cube octa dodeca icosa; do
  mpirun -np 2 ../../build/lmp -in in.jam_$name -screen none -log log.$(date +%d%b%y).jam_$name.g++.2
done
