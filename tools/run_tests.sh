#!/usr/bin/env bash
# README command 2: set up (first time only), build, and run the whole test suite.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
"$repo/tools/setup.sh"
cd "${POLYHEDRON_BUILD_DIR:-$repo/build}"
ctest --output-on-failure -j2
