#!/usr/bin/env bash
# Runs the four Prolog benchmarks in this engine (rpl) and in SWI-Prolog side by side, several
# times each, interleaved, and prints median CPU time, peak memory and their ratios, plus this
# engine's inferences per second on nrev30 (496 inferences per reverse).
# usage: bench/prolog/run.sh [RPL] [RUNS]    (default build-prolog/bin/rpl, 5 runs)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
rpl=${1:-$here/../../build-prolog/bin/rpl}
runs=${2:-5}
if ! command -v swipl >/dev/null; then
  echo "installing swi-prolog-nox..." >&2
  sudo apt-get install -y swi-prolog-nox >/dev/null || apt-get install -y swi-prolog-nox >/dev/null
fi
[ -x "$rpl" ] || { echo "no rpl at $rpl (build the rpl target first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Prints "user+sys seconds  peak KB" of one run; its output must match the expected last line.
measure() {
  /usr/bin/time -f "%U %S %M" -o "$tmp/time" "$@" >"$tmp/out" 2>"$tmp/err" || {
    echo "failed: $*" >&2; cat "$tmp/err" >&2; exit 1; }
  awk '{printf "%.3f %d\n", $1 + $2, $3}' "$tmp/time"
}
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

printf "%-11s %10s %10s %7s %10s %10s %7s\n" benchmark "rpl s" "swipl s" ratio "rpl KB" "swipl KB" ratio
for b in nrev30 queens8 facts_scan facts_join; do
  : >"$tmp/rpl.t"; : >"$tmp/swi.t"; : >"$tmp/rpl.m"; : >"$tmp/swi.m"
  for _ in $(seq "$runs"); do
    read -r t m < <(measure "$rpl" "$here/$b.rpl"); echo "$t" >>"$tmp/rpl.t"; echo "$m" >>"$tmp/rpl.m"
    read -r t m < <(measure swipl "$here/$b.pl"); echo "$t" >>"$tmp/swi.t"; echo "$m" >>"$tmp/swi.m"
  done
  rt=$(median <"$tmp/rpl.t"); st=$(median <"$tmp/swi.t")
  rm_=$(median <"$tmp/rpl.m"); sm=$(median <"$tmp/swi.m")
  printf "%-11s %10s %10s %7.2f %10s %10s %7.2f\n" "$b" "$rt" "$st" \
    "$(echo "$rt / $st" | bc -l)" "$rm_" "$sm" "$(echo "$rm_ / $sm" | bc -l)"
  if [ "$b" = nrev30 ]; then nrev_time=$rt; fi
done
echo "rpl nrev30: $(echo "49600000 / $nrev_time / 1000000" | bc -l | xargs printf "%.1f") M inferences/s (LIPS)"
