#!/usr/bin/env bash
# Runs the Prolog benchmarks in this engine (rpl) and in SWI-Prolog side by side, several times
# each, interleaved, and prints median CPU time (with the spread: fastest and slowest run),
# peak memory and their ratios, plus this engine's inferences per second on nrev30 (496
# inferences per reverse). Every run's output must be the line each program names in its last
# comment (";; => LINE" in NAME.rpl, "% => LINE" in NAME.pl); a mismatch fails the script.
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

# Prints "user+sys seconds  peak KB" of one run of "$2..." whose output must be "$1".
measure() {
  local expected=$1
  shift
  /usr/bin/time -f "%U %S %M" -o "$tmp/time" "$@" >"$tmp/out" 2>"$tmp/err" || {
    echo "failed: $*" >&2; cat "$tmp/err" >&2; exit 1; }
  if [ "$(cat "$tmp/out")" != "$expected" ]; then
    echo "wrong output from $*: expected '$expected', got '$(head -c 200 "$tmp/out")'" >&2
    exit 1
  fi
  awk '{printf "%.3f %d\n", $1 + $2, $3}' "$tmp/time"
}
expected() {
  local line
  line=$(sed -n "s/^$2 => //p" "$1" | tail -n 1)
  [ -n "$line" ] || { echo "$1 names no expected output ('$2 => LINE')" >&2; exit 2; }
  echo "$line"
}
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

spread() { sort -n | awk 'NR == 1 {lo = $1} {hi = $1} END {printf "%s-%s", lo, hi}'; }

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf "%-15s %10s %13s %10s %13s %7s %9s %9s %7s\n" benchmark "rpl s" "rpl spread" "swipl s" \
  "swipl spread" ratio "rpl KB" "swipl KB" ratio
for b in nrev30 queens8 facts_scan facts_join facts_full_scan; do
  want_rpl=$(expected "$here/$b.rpl" ";;")
  want_swi=$(expected "$here/$b.pl" "%")
  : >"$tmp/rpl.t"; : >"$tmp/swi.t"; : >"$tmp/rpl.m"; : >"$tmp/swi.m"
  for _ in $(seq "$runs"); do
    measure "$want_rpl" "$rpl" "$here/$b.rpl" >"$tmp/one"
    read -r t m <"$tmp/one"; echo "$t" >>"$tmp/rpl.t"; echo "$m" >>"$tmp/rpl.m"
    measure "$want_swi" swipl "$here/$b.pl" >"$tmp/one"
    read -r t m <"$tmp/one"; echo "$t" >>"$tmp/swi.t"; echo "$m" >>"$tmp/swi.m"
  done
  rt=$(median <"$tmp/rpl.t"); st=$(median <"$tmp/swi.t")
  rm_=$(median <"$tmp/rpl.m"); sm=$(median <"$tmp/swi.m")
  printf "%-15s %10s %13s %10s %13s %7.2f %9s %9s %7.2f\n" "$b" "$rt" "$(spread <"$tmp/rpl.t")" \
    "$st" "$(spread <"$tmp/swi.t")" "$(echo "$rt / $st" | bc -l)" "$rm_" "$sm" \
    "$(echo "$rm_ / $sm" | bc -l)"
  if [ "$b" = nrev30 ]; then nrev_time=$rt; fi
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "rpl nrev30: $(echo "49600000 / $nrev_time / 1000000" | bc -l | xargs printf "%.1f") M inferences/s (LIPS)"
