#!/usr/bin/env bash
# The soak (issue 12): builds soak_bench in BUILD_DIR (default build/, configured by ./dev) and
# runs it in one process: pick-two-cups projected 10,000 times (seeds 1 to 10,000), 1,000,000
# short tasks (ten to a top-level plan), and a plan of a simulated day (86,400 s) whose
# whenever monitor watches a light toggled every 60 s. Each is sampled for resident memory,
# open file descriptors and memory mappings; the bounds are checked (resident memory after the
# first tenth grows by at most 5 % by the end, descriptors and mappings not at all) and the
# curves drawn to bench/soak/soak-memory.png and soak-handles.png. Arguments go to soak_bench
# (--projections N --tasks N --day SECONDS --out DIR). The plans' own warnings (ARPLACE
# extrapolations, thousands of lines) are dropped from stderr; anything else shows.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD_DIR=${BUILD_DIR:-build}
cmake --build "$BUILD_DIR" --target soak_bench
"$BUILD_DIR/bin/soak_bench" "$@" 2> >(grep -v '^warning: ARPLACE' >&2)
