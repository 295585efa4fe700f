#!/usr/bin/env bash
# The online ARPLACE figures against issue 10's targets: builds arplace_bench in BUILD_DIR
# (default build/, configured by ./dev) and runs it. Each figure is printed beside a peer from
# the same run.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD_DIR=${BUILD_DIR:-build}
cmake --build "$BUILD_DIR" --target arplace_bench
"$BUILD_DIR/bin/arplace_bench"
