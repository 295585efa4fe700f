#!/usr/bin/env bash
# The offline learning pipeline against issue 10's targets: `rpl learn` for both arms
# (2 x 12 x 350 episodes, the SVMs and the PDM) <= 10 s on 2 cores, and re-learning both from
# saved experience sets <= 3 s. Each beside a peer from the same run: the simulator's own sweep
# (4,900 cells x its episodes per cell of the same scenario code through `rpl sim sweep`), and, inside learn_bench,
# libsvm's training alone on the same data. CPU time (user + sys) and wall time, the median of
# RUNS runs with the range.
#
#   bench/learn/run.sh                 # 5 runs of each (RUNS=3 for a quick look)
#   BUILD_DIR=... bench/learn/run.sh   # another build
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD_DIR=${BUILD_DIR:-build}
RUNS=${RUNS:-5}
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
cmake --build "$BUILD_DIR" --target rpl arplan_sim_module arplan_learn_module learn_bench \
  >"$TMP/build.log" 2>&1 || { cat "$TMP/build.log" >&2; exit 1; }
RPL="$BUILD_DIR/bin/rpl"
W=examples/worlds/kitchen.rpl

# Runs "$@" once; appends "cpu_s wall_s" to the file named first.
measure() {
  local into=$1
  shift
  local TIMEFORMAT='%3R %3U %3S'
  { time "$@" >"$TMP/out" 2>"$TMP/err"; } 2>"$TMP/times" || { cat "$TMP/err" >&2; exit 1; }
  awk '{ printf "%.3f %.3f\n", $2 + $3, $1 }' "$TMP/times" >>"$into"
}
# "median [min, max]" of column $2 of file $1.
summary() {
  cut -d' ' -f"$2" "$1" | sort -n |
    awk '{ v[NR] = $1 } END { m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2;
                              printf "%.2f s [%.2f, %.2f]", m, v[1], v[NR] }'
}
median() { cut -d' ' -f"$2" "$1" | sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

learn_both() {
  for arm in left right; do
    "$RPL" learn --world $W --arm $arm --out "$TMP/$arm.gsm.json" --experience "$TMP/$arm.csv"
  done
}
relearn_both() {
  for arm in left right; do
    "$RPL" learn --world $W --arm $arm --out "$TMP/$arm.re.gsm.json" --from-experience "$TMP/$arm.csv"
  done
}
sweep() { "$RPL" sim sweep --world $W --cup -0.15,0.2 --arm left --png "$TMP/sweep.png" >"$TMP/sweep.json"; }

: >"$TMP/learn.t"; : >"$TMP/relearn.t"; : >"$TMP/sweep.t"
learn_both >/dev/null 2>&1  # warms the page cache and the modules
for ((i = 0; i < RUNS; i++)); do
  measure "$TMP/learn.t" learn_both
  measure "$TMP/relearn.t" relearn_both
  measure "$TMP/sweep.t" sweep
done
# The sweep's JSON says how many cells and episodes per cell it ran.
sweep_episodes=$(sed -E 's/.*"cells":([0-9]+).*"episodes":([0-9]+).*/\1 \2/' "$TMP/sweep.json" | awk '{ print $1 * $2 }')
cmp -s "$TMP/left.gsm.json" "$TMP/left.re.gsm.json" && same=yes || same=NO

echo "bench/learn on $(nproc) cores, $RUNS runs, load before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| figure | wall | cpu | target |"
echo "|---|---|---|---|"
echo "| rpl learn, both arms (8,400 episodes) | $(summary "$TMP/learn.t" 2) | $(summary "$TMP/learn.t" 1) | <= 10 s |"
echo "| rpl learn --from-experience, both arms | $(summary "$TMP/relearn.t" 2) | $(summary "$TMP/relearn.t" 1) | <= 3 s |"
echo "| peer: rpl sim sweep ($sweep_episodes episodes) | $(summary "$TMP/sweep.t" 2) | $(summary "$TMP/sweep.t" 1) | |"
awk -v l="$(median "$TMP/learn.t" 2)" -v s="$(median "$TMP/sweep.t" 2)" -v n="$sweep_episodes" \
  'BEGIN { printf "episodes per second: rpl learn %.0f, the sweep %.0f (ratio %.2f)\n", 8400 / l, n / s, (8400 / l) / (n / s) }'
echo "re-learned model identical to the learned one: $same"
echo
"$BUILD_DIR/bin/learn_bench" "$RUNS"
