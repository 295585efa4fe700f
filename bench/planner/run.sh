#!/usr/bin/env bash
# Transformational planning against issue 11's target (planning the two-cup task, every
# projection included, 10 seeds per evaluation, <= 0.2 s on one core): builds planner_bench in
# BUILD_DIR (default build/, configured by ./dev) and runs it. The figure is printed beside the
# projections alone, the same projections of the same plans measured in the same run. The
# kitchen's cup 1 lies outside the shipped GSM's training range, so every projection warns that
# its ARPLACE map is an extrapolation; those warnings are counted, not printed.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD_DIR=${BUILD_DIR:-build}
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
cmake --build "$BUILD_DIR" --target planner_bench
status=0
"$BUILD_DIR/bin/planner_bench" 2>"$TMP/err" || status=$?
warnings=$(grep -c 'the map is an extrapolation$' "$TMP/err" || true)
grep -v 'the map is an extrapolation$' "$TMP/err" >&2 || true
echo "  ($warnings ARPLACE extrapolation warnings on stderr, not shown)"
exit "$status"
