#!/usr/bin/env bash
# Runtime benchmark: each program in the dialect next to the same algorithm in Lua 5.4, in the
# same run, interleaved so machine noise hits both alike. Prints a markdown table of medians,
# peak memory and ratios against the targets of issue 2. Figures are ratios; absolute times on
# these machines drift.
#
#   bench/runtime/run.sh            # 7 runs of each program (RUNS=3 for a quick look)
#   BUILD_DIR=... bench/runtime/run.sh   # benchmark another build of rpl
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
RUNS="${RUNS:-7}"
STARTUP_RUNS="${STARTUP_RUNS:-31}"
BUILD_DIR="${BUILD_DIR:-$ROOT/build-bench}"
BUILD_TYPE="${BUILD_TYPE:-Release}"
PROGRAMS=(fib tak cons fold)

need_package() {  # command, Debian package
  command -v "$1" >/dev/null 2>&1 && return 0
  apt-get install -y "$2" >/dev/null 2>&1 || { apt-get update >/dev/null && apt-get install -y "$2" >/dev/null; }
}
need_package lua5.4 lua5.4
[ -x /usr/bin/time ] || need_package /usr/bin/time time

# A Release build of its own, so the figures do not depend on how the developer's build/ is set.
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DARPLAN_BUILD_SIM=OFF \
    -DCMAKE_BUILD_TYPE="$BUILD_TYPE" >/dev/null
fi
cmake --build "$BUILD_DIR" -j"$(nproc)" --target rpl >"$BUILD_DIR/bench-build.log" 2>&1 ||
  { cat "$BUILD_DIR/bench-build.log" >&2; exit 1; }
RPL="$BUILD_DIR/bin/rpl"
LUA="$(command -v lua5.4)"

LOAD_BEFORE=$(cut -d' ' -f1-3 /proc/loadavg)
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT

# Runs "$@" once; prints "cpu_ms wall_ms peak_rss_kb" and leaves its stdout in $TMP/out. CPU time
# (user + sys) is the main figure: these machines are shared, and wall time counts the time a
# process waits for a core.
measure() {
  local TIMEFORMAT='%3R %3U %3S'
  { time /usr/bin/time -f '%M' -o "$TMP/rss" "$@" >"$TMP/out" 2>"$TMP/err"; } 2>"$TMP/times"
  awk -v m="$(tail -n1 "$TMP/rss")" '{ printf "%.1f %.1f %d\n", ($2 + $3) * 1000, $1 * 1000, m }' "$TMP/times"
}

median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
maximum() { sort -n | tail -n1; }
normalized() { tr -d '[:space:]' <"$TMP/out"; }

declare -A RPL_MS LUA_MS RPL_WALL LUA_WALL RPL_KB LUA_KB AGREE
status=0
for p in "${PROGRAMS[@]}"; do
  : >"$TMP/$p.rpl.t"
  : >"$TMP/$p.lua.t"
  # One unmeasured run of each warms the page cache and gives the reference outputs.
  "$RPL" "$HERE/$p.rpl" | tr -d '[:space:]' >"$TMP/$p.rpl.ref"
  "$LUA" "$HERE/$p.lua" | tr -d '[:space:]' >"$TMP/$p.lua.ref"
  AGREE[$p]=yes
  cmp -s "$TMP/$p.rpl.ref" "$TMP/$p.lua.ref" || { AGREE[$p]="NO ($(cat "$TMP/$p.rpl.ref") vs $(cat "$TMP/$p.lua.ref"))"; status=1; }
  for ((i = 0; i < RUNS; i++)); do
    # Alternate which goes first, so neither always runs on a warmer or cooler machine.
    for impl in $([ $((i % 2)) -eq 0 ] && echo "rpl lua" || echo "lua rpl"); do
      if [ "$impl" = rpl ]; then measure "$RPL" "$HERE/$p.rpl" >>"$TMP/$p.rpl.t"; else measure "$LUA" "$HERE/$p.lua" >>"$TMP/$p.lua.t"; fi
      normalized | cmp -s - "$TMP/$p.$impl.ref" || { AGREE[$p]="NO (output changed between runs)"; status=1; }
    done
  done
  RPL_MS[$p]=$(cut -d' ' -f1 "$TMP/$p.rpl.t" | median)
  LUA_MS[$p]=$(cut -d' ' -f1 "$TMP/$p.lua.t" | median)
  RPL_WALL[$p]=$(cut -d' ' -f2 "$TMP/$p.rpl.t" | median)
  LUA_WALL[$p]=$(cut -d' ' -f2 "$TMP/$p.lua.t" | median)
  RPL_KB[$p]=$(cut -d' ' -f3 "$TMP/$p.rpl.t" | maximum)
  LUA_KB[$p]=$(cut -d' ' -f3 "$TMP/$p.lua.t" | maximum)
done

# Startup: interleaved like the rest, and many runs, since one is a few milliseconds.
: >"$TMP/start.rpl"
: >"$TMP/start.true"
for ((i = 0; i < STARTUP_RUNS; i++)); do
  measure "$RPL" -e nil >>"$TMP/start.rpl"
  measure /bin/true >>"$TMP/start.true"
done
START_RPL=$(cut -d' ' -f1 "$TMP/start.rpl" | median)
START_TRUE=$(cut -d' ' -f1 "$TMP/start.true" | median)
START_RPL_WALL=$(cut -d' ' -f2 "$TMP/start.rpl" | median)
START_TRUE_WALL=$(cut -d' ' -f2 "$TMP/start.true" | median)
START_RSS=$(cut -d' ' -f3 "$TMP/start.rpl" | maximum)
LOAD_AFTER=$(cut -d' ' -f1-3 /proc/loadavg)

mark() { awk -v v="$1" -v t="$2" 'BEGIN { print (v <= t) ? "met" : "**not met**" }'; }

echo "## ARPlan runtime vs Lua 5.4"
echo
echo "- machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
echo "- rpl: $RPL ($(grep -m1 '^CMAKE_BUILD_TYPE:' "$BUILD_DIR/CMakeCache.txt" | cut -d= -f2) build), lua: $("$LUA" -v 2>&1 | cut -d' ' -f1-2)"
echo "- $RUNS runs each, interleaved; time is the median CPU time (user + sys), wall time in"
echo "  parentheses; memory is the largest peak RSS"
echo "- load average before: $LOAD_BEFORE, after: $LOAD_AFTER (above $(nproc), other work shared the cores)"
echo
echo "| program | rpl ms | lua ms | rpl/lua | target | | rpl MB | lua MB | target | | outputs agree |"
echo "|---|---:|---:|---:|---|---|---:|---:|---|---|---|"
for p in "${PROGRAMS[@]}"; do
  ratio=$(awk -v a="${RPL_MS[$p]}" -v b="${LUA_MS[$p]}" 'BEGIN { printf "%.2f", a / b }')
  target=1.0
  [ "$p" = cons ] && target=0.5
  rmb=$(awk -v k="${RPL_KB[$p]}" 'BEGIN { printf "%.1f", k / 1024 }')
  lmb=$(awk -v k="${LUA_KB[$p]}" 'BEGIN { printf "%.1f", k / 1024 }')
  mem_target="" mem_mark=""
  if [ "$p" = cons ]; then mem_target="≤ 150 MB"; mem_mark=$(mark "$rmb" 150); fi
  printf '| %s | %.0f (%.0f) | %.0f (%.0f) | %s | ≤ %s | %s | %s | %s | %s | %s | %s |\n' "$p" \
    "${RPL_MS[$p]}" "${RPL_WALL[$p]}" "${LUA_MS[$p]}" "${LUA_WALL[$p]}" "$ratio" "$target" "$(mark "$ratio" "$target")" "$rmb" "$lmb" \
    "$mem_target" "$mem_mark" "${AGREE[$p]}"
done
diff_ms=$(awk -v a="$START_RPL" -v b="$START_TRUE" 'BEGIN { printf "%.1f", a - b }')
diff_wall=$(awk -v a="$START_RPL_WALL" -v b="$START_TRUE_WALL" 'BEGIN { printf "%.1f", a - b }')
echo
echo "| startup ($STARTUP_RUNS runs) | \`rpl -e nil\` ms | \`/bin/true\` ms | difference ms | target | | rpl MB |"
echo "|---|---:|---:|---:|---|---|---:|"
printf '| CPU | %s | %s | %s | ≤ 10 | %s | %s |\n' "$START_RPL" "$START_TRUE" "$diff_ms" \
  "$(mark "$diff_ms" 10)" "$(awk -v k="$START_RSS" 'BEGIN { printf "%.1f", k / 1024 }')"
printf '| wall | %s | %s | %s | ≤ 10 | %s | |\n' "$START_RPL_WALL" "$START_TRUE_WALL" "$diff_wall" \
  "$(mark "$diff_wall" 10)"
exit $status
