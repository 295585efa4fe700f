#!/usr/bin/env bash
# The plan layer's figures against issue 5's targets: builds plans_bench in BUILD_DIR (default
# build/, configured by ./dev) and runs it. Each figure is printed beside a peer from the same run.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD_DIR=${BUILD_DIR:-build}
cmake --build "$BUILD_DIR" --target plans_bench
"$BUILD_DIR/bin/plans_bench"
