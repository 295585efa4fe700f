#!/usr/bin/env bash
# The simulator's figures against issue 4's targets: builds sim_bench in BUILD_DIR (default
# build/, configured by ./dev) and runs it. It prints each figure with the machine's core count.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD_DIR=${BUILD_DIR:-build}
cmake --build "$BUILD_DIR" --target sim_bench
"$BUILD_DIR/bin/sim_bench"
