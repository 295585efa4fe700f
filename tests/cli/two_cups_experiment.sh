#!/usr/bin/env bash
# `rpl experiment two-cups` on a reduced grid (20 and 60 cm, 3 seeds): the table, the CSV and
# the plot; the planner transforms the plan at 20 cm, making it faster, and leaves it alone at
# 60 cm; the result does not depend on the thread count; at the kitchen's own spacing the cups
# stand where its world file puts them; bad arguments exit 2 and bad files 1.
set -u
RPL=$1
SOURCE=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$out"  # the default world and plan are compiled in: no files needed here

# The value of column NAME in the CSV row whose distance_m is DISTANCE.
field() {
  awk -F, -v d="$2" -v name="$3" 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    $1 == d { print $col[name] }' "$1"
}

"$RPL" experiment two-cups --distances 20,60 --seeds 3 --threads 2 --out "$out/a.csv" \
  --png "$out/a.png" >"$out/a.txt" 2>"$out/err" || fail "two-cups exited $?: $(cat "$out/err")"
grep -q "3 seeds per distance" "$out/a.txt" || fail "no seeds line: $(cat "$out/a.txt")"
[ "$(grep -c '^  [0-9]* cm ' "$out/a.txt")" -eq 2 ] || fail "not 2 distances: $(cat "$out/a.txt")"
grep -q "^  20 cm .* applied .*| ~48 *~32 *yes$" "$out/a.txt" || fail "20 cm row: $(cat "$out/a.txt")"
grep -q "^  60 cm .*| ~48 *~48 *no$" "$out/a.txt" || fail "60 cm row: $(cat "$out/a.txt")"
grep -q "rules applied: merge-pick-up-locations" "$out/a.txt" || fail "no rule: $(cat "$out/a.txt")"
grep -q "^wrote $out/a.csv$" "$out/a.txt" || fail "the CSV is not announced"
head -c 8 "$out/a.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || fail "a.png is no PNG"

[ "$(wc -l <"$out/a.csv")" -eq 3 ] || fail "not a header and 2 rows: $(cat "$out/a.csv")"
head -1 "$out/a.csv" | grep -q "^distance_m,seeds,.*,applied,.*,p_value,.*,default_durations_s,transformed_durations_s$" ||
  fail "CSV header: $(head -1 "$out/a.csv")"
[ "$(field "$out/a.csv" 0.200 applied)" = yes ] || fail "not applied at 20 cm"
[ "$(field "$out/a.csv" 0.200 rules)" = merge-pick-up-locations ] || fail "rule at 20 cm"
awk -v a="$(field "$out/a.csv" 0.200 transformed_mean_s)" -v b="$(field "$out/a.csv" 0.200 default_mean_s)" \
  'BEGIN { exit !(a + 5 < b) }' || fail "the transformed plan is not faster at 20 cm"
awk -v p="$(field "$out/a.csv" 0.200 p_value)" 'BEGIN { exit !(p < 0.01) }' ||
  fail "p at 20 cm is $(field "$out/a.csv" 0.200 p_value)"
[ "$(field "$out/a.csv" 0.200 transformed_success)" = 1.000 ] || fail "the transformed plan fails"
[ "$(field "$out/a.csv" 0.600 applied)" = no ] || fail "applied at 60 cm"
[ "$(field "$out/a.csv" 0.600 default_durations_s)" = "$(field "$out/a.csv" 0.600 transformed_durations_s)" ] ||
  fail "the plan left alone at 60 cm has other durations"
[ "$(field "$out/a.csv" 0.600 p_value)" = 1 ] || fail "p at 60 cm is not 1"
[ "$(field "$out/a.csv" 0.600 default_durations_s | wc -w)" -eq 3 ] || fail "not 3 seeds at 60 cm"

"$RPL" experiment two-cups --distances 20,60 --seeds 3 --threads 1 --out "$out/b.csv" >/dev/null 2>&1 ||
  fail "two-cups on one thread failed"
cmp -s "$out/a.csv" "$out/b.csv" || fail "one thread and two give different results"

# At the kitchen's own 40 cm the cups stand as examples/worlds/kitchen.rpl has them.
"$RPL" experiment two-cups --distances 40 --seeds 2 --world "$SOURCE/examples/worlds/kitchen.rpl" \
  --plan "$SOURCE/examples/pick-two-cups.rpl" --out "$out/c.csv" >"$out/c.txt" 2>"$out/err" ||
  fail "two-cups at 40 cm exited $?: $(cat "$out/err")"
[ "$(cut -d, -f3-6 "$out/c.csv" | tail -1)" = "-0.2000,0.1000,0.2000,0.1000" ] ||
  fail "cups at 40 cm: $(cat "$out/c.csv")"
grep -q "world kitchen ($SOURCE/examples/worlds/kitchen.rpl)" "$out/c.txt" || fail "world not named"

# On a table turned by 90 degrees the cups move along its own long axis (world y here).
sed -e 's/(table table-1 :pose (0.0 0.4 0.0)/(table table-1 :pose (0.0 0.4 1.5707963267948966)/' \
  -e '/cup-positions/,/0.45 0.30))/d' "$SOURCE/examples/worlds/kitchen.rpl" >"$out/turned.rpl"
grep -q "1.5707963267948966" "$out/turned.rpl" || fail "the turned kitchen is not turned"
"$RPL" experiment two-cups --distances 20 --seeds 2 --world "$out/turned.rpl" --out "$out/d.csv" \
  >/dev/null 2>"$out/err" || fail "two-cups on a turned table exited $?: $(cat "$out/err")"
[ "$(cut -d, -f3-6 "$out/d.csv" | tail -1)" = "0.0000,0.0000,0.0000,0.2000" ] ||
  fail "cups on the turned table: $(cat "$out/d.csv")"

expect() {  # STATUS TEXT ARGS...: exits STATUS and says TEXT on stderr
  local status=$1 text=$2
  shift 2
  "$RPL" experiment two-cups "$@" >"$out/o" 2>"$out/e"
  local got=$?
  [ $got -eq "$status" ] || fail "two-cups $* exited $got, not $status: $(cat "$out/e")"
  grep -qF -- "$text" "$out/e" || fail "two-cups $* did not say '$text': $(cat "$out/e")"
}
expect 2 "--seeds expects an integer from 2" --seeds 1
expect 2 "--distances must be positive" --distances 20,-5
expect 2 "--distances expects a number, got 'x'" --distances 20,x
expect 2 "unknown argument '--seed'" --seed 3
expect 2 "--timeout must be a positive" --timeout 0
expect 1 "nowhere.rpl" --world "$out/nowhere.rpl"
sed '/cup-2/d' "$SOURCE/examples/worlds/kitchen.rpl" >"$out/one-cup.rpl"
expect 1 "has no cup named cup-2" --world "$out/one-cup.rpl" --out "$out/x.csv"
[ ! -e "$out/x.csv" ] || fail "a failed run wrote its CSV"
expect 1 "at 300 cm: world kitchen: cup-1" --distances 300 --seeds 2
printf '(def-top-level-plan broken () (no-such-function))\n' >"$out/broken.rpl"
expect 1 "no-such-function" --plan "$out/broken.rpl" --distances 20 --seeds 2
expect 1 "$out/nodir/x.png" --distances 20 --seeds 2 --png "$out/nodir/x.png"

"$RPL" experiment two-cups --help | grep -q "usage: rpl experiment two-cups" || fail "no --help"
"$RPL" experiment --help | grep -q "two-cups" || fail "rpl experiment --help does not name two-cups"
echo "all rpl two-cups checks passed"
