#!/usr/bin/env bash
# rpl arplace end to end over the hand-built circle GSMs of tests/conformance/data (the left
# arm succeeds within 0.3 m of the cup plus (0.15, -0.55)): the JSON line for one cup, an arm,
# two cups with their arms, a world's tables, the CSV; and each bad input's one clear error,
# with nothing written; --png's pictures (one map, panels) through the pictures module, which
# rpl itself does not link. Then rpl run --locations and rpl trace --gsm with the Listing 1 query.
set -u
RPL=$1
ROOT=$2
DATA=$ROOT/tests/conformance/data
WORLD=$ROOT/examples/worlds/kitchen.rpl
G=(--gsm "$DATA/circle-left.gsm.json" --gsm "$DATA/circle-right.gsm.json")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
json='^\{"best": \[-?[0-9.]+, -?[0-9.]+, 1\.570796\], "probability": [0-9.]+, "arms": '
left='"left"\}$'
right='"right"\}$'
pair='\["left", "right"\]\}$'

line=$("$RPL" arplace --cup -0.2,0.1 "${G[@]}") || fail "one cup exited $?"
[[ $line =~ $json$left ]] || fail "one cup: $line"
[[ $line == *'"probability": 1.000000'* ]] || fail "a certain cup in reach: $line"
line=$("$RPL" arplace --cup -0.2,0.1,0.01,0,0.01 --arm right --robot-sigma 0.05 "${G[@]}")
[[ $line =~ $json$right ]] || fail "--arm right: $line"
line=$("$RPL" arplace --cup -0.2,0.1 --cup 0.2,0.1 "${G[@]}" --csv "$out/map.csv")
[[ $line =~ $json$pair ]] || fail "two cups: $line"
head -1 "$out/map.csv" | grep -q '^x,y,probability$' || fail "no CSV header"
line=$("$RPL" arplace --cup -0.2,0.1 "${G[@]}" --world "$WORLD") || fail "--world exited $?"
[[ $line =~ $json$left ]] || fail "--world: $line"

# --png: a whole PNG of the size the picture has (one map; the panels three times as wide).
png_size() {  # FILE -> "WIDTH HEIGHT", or nothing when FILE is not a PNG
  python3 -c 'import struct, sys
d = open(sys.argv[1], "rb").read()
if d[:8] == b"\x89PNG\r\n\x1a\n" and d[12:16] == b"IHDR" and d[-8:-4] == b"IEND":
    print(*struct.unpack(">II", d[16:24]))' "$1"
}
ldd "$RPL" | grep -qi cairo && fail "rpl links Cairo: $(ldd "$RPL" | grep -i cairo)"
"$RPL" arplace --cup -0.2,0.1,0.0004,0,0.0004 --arm left "${G[@]}" --png "$out/one.png" \
  >"$out/o" || fail "--png exited $?"
[[ $(cat "$out/o") =~ $json$left ]] || fail "--png changed the answer: $(cat "$out/o")"
read -r w1 h1 <<<"$(png_size "$out/one.png")"
[ "${w1:-0}" -gt 300 ] && [ "${h1:-0}" -gt 200 ] || fail "one cup: not a whole PNG"
"$RPL" arplace --cup -0.2,0.1 --cup 0.2,0.1 "${G[@]}" --png "$out/two.png" >/dev/null ||
  fail "two cups --png exited $?"
read -r w2 h2 <<<"$(png_size "$out/two.png")"
[ "${w2:-0}" -gt $((2 * w1)) ] || fail "two cups: not three panels side by side ($w2 x $h2)"
"$RPL" arplace --cup -0.2,0.1 --arm both "${G[@]}" --png "$out/both.svg" >/dev/null ||
  fail "--arm both --png exited $?"
[ "$(grep -c '^<svg\|</svg>' "$out/both.svg")" -ge 1 ] || fail "--arm both: no SVG"
ARPLAN_PICTURES_MODULE=$out/none.so "$RPL" arplace --cup 0,0.1 "${G[@]}" --png "$out/m.png" \
  >"$out/o" 2>"$out/e"
[ $? -eq 1 ] && grep -q "cannot load the pictures module" "$out/e" && [ ! -e "$out/m.png" ] ||
  fail "a missing pictures module: $(cat "$out/e")"
"$RPL" arplace --cup 0,0.1 "${G[@]}" --png "$out/no/dir/m.png" --csv "$out/m.csv" >"$out/o" 2>"$out/e"
[ $? -eq 1 ] && [ "$(wc -l <"$out/e")" -eq 1 ] && grep -q "cannot write $out/no/dir/m.png" "$out/e" ||
  fail "an unwritable --png: $(cat "$out/e")"
[ ! -s "$out/o" ] && [ ! -e "$out/m.csv" ] || fail "an unwritable --png wrote output"
"$RPL" arplace --cup 0,0.1 "${G[@]}" --png "$out/m.png" --csv "$out/no/dir/m.csv" >"$out/o" 2>"$out/e"
[ $? -eq 1 ] && [ ! -e "$out/m.png" ] && [ ! -s "$out/o" ] ||
  fail "an unwritable --csv left the PNG: $(cat "$out/e")"
"$RPL" arplace --cup 0,0.1 "${G[@]}" --png "$out/m.jpeg" >"$out/o" 2>"$out/e"
[ $? -eq 1 ] && grep -q "m.jpeg" "$out/e" && [ ! -e "$out/m.jpeg" ] || fail "--png m.jpeg: $(cat "$out/e")"

# Bad input: exit 1 (2 for usage), one line naming the input, no CSV or PNG written.
bad() {  # STATUS PATTERN ARGS...
  local status=$1 pattern=$2
  shift 2
  "$RPL" arplace "$@" --csv "$out/bad.csv" --png "$out/bad.png" >"$out/o" 2>"$out/e"
  local got=$?
  [ "$got" -eq "$status" ] || fail "arplace $*: exit $got, expected $status: $(cat "$out/e")"
  grep -qE -- "$pattern" "$out/e" || fail "arplace $*: $(cat "$out/e")"
  [ ! -s "$out/o" ] && [ ! -e "$out/bad.csv" ] && [ ! -e "$out/bad.png" ] ||
    fail "arplace $*: wrote output"
}
bad 1 "the object at \(3.000, 3.000\) is on none of the 1 known table" --cup 3,3 "${G[@]}" --world "$WORLD"
bad 1 "--cup 0,0.1,0.01,0.02,0.01: the covariance is not positive semi-definite" \
  --cup 0,0.1,0.01,0.02,0.01 "${G[@]}"
bad 1 "--samples 0: expected a number of samples" --cup 0,0.1 --samples 0 "${G[@]}"
bad 1 "$out/none.json" --cup 0,0.1 --gsm "$out/none.json"
printf '{"format": "arplan-gsm", "version": 1' >"$out/cut.json"
bad 1 "$out/cut.json" --cup 0,0.1 --gsm "$out/cut.json"
bad 1 "a second GSM for the left arm" --cup 0,0.1 --gsm "$DATA/circle-left.gsm.json" \
  --gsm "$DATA/circle-left.gsm.json"
bad 1 "circle-left.gsm.json: the GSM is for the left arm, but --arm is right" --cup 0,0.1 \
  --arm right --gsm "$DATA/circle-left.gsm.json"
bad 1 "more cups than arms" --cup 0,0.1 --cup 0.1,0.1 --cup 0.2,0.1 "${G[@]}"
printf 'x,y\n' >"$out/p.csv"
bad 1 "$out/p.csv:1: expected x,y" --cup 0,0.1 "${G[@]}" --robot-particles "$out/p.csv"
bad 1 "$out/w.rpl" --cup 0,0.1 "${G[@]}" --world "$out/w.rpl"
bad 2 "--cup 0,a: expected X,Y" --cup 0,a
bad 2 "give at least one --cup" "${G[@]}"
bad 2 "--arm needs left, right or both" --cup 0,0.1 --arm middle

# In the sandbox only the shipped models are open: a GSM file is refused like any file.
"$RPL" --sandbox -e "(progn (setq *arplace-models* '(:left \"$DATA/circle-left.gsm.json\"))
  (setq *supporting-planes* '((:name t1 :centre (0.0 0.4) :yaw 0.0 :length 1.6 :width 0.8 :height 0.75)))
  (arplace (make-effective-designator (make-designator 'object nil)
             :data '(:position (0.0 0.1 0.77))) :arm :left))" >"$out/o" 2>"$out/e"
[ $? -eq 1 ] && grep -q "arplace: file access is disabled in the sandbox" "$out/e" ||
  fail "a sandboxed GSM file: $(cat "$out/e")"

# rpl run --locations: FIXED's places, recorded in the header; a bad strategy is a usage error.
plan=$out/plan.rpl
{
  echo "(setq *arplace-models* '(:left \"$DATA/reach-left.gsm.json\" :right \"$DATA/reach-right.gsm.json\"))"
  cat "$ROOT/examples/pick-two-cups.rpl"
} >"$plan"
"$RPL" run "$plan" --world "$WORLD" --locations fixed --trace "$out/fixed.jsonl" >"$out/run.txt" ||
  fail "--locations fixed exited $?: $(cat "$out/run.txt")"
head -1 "$out/fixed.jsonl" | grep -q '"locations": ":fixed"' || fail "no strategy in the header"
head -1 "$out/fixed.jsonl" | grep -q '"supporting-planes": "((:name table-1' ||
  fail "no supporting planes in the header"
"$RPL" run "$plan" --world "$WORLD" --trace "$out/arplace.jsonl" >"$out/run.txt" ||
  fail "the default strategy exited $?: $(cat "$out/run.txt")"
head -1 "$out/arplace.jsonl" | grep -q '"locations": ":arplace"' || fail "not ARPLACE by default"
cmp -s <(grep at-location "$out/fixed.jsonl") <(grep at-location "$out/arplace.jsonl") &&
  fail "the two strategies went to the same places"
"$RPL" run "$plan" --world "$WORLD" --locations nearest >/dev/null 2>&1
[ $? -eq 2 ] || fail "--locations nearest should be a usage error"

# The paper's Listing 1 (without def-behavior-flaw) over the saved trace.
query='(and (task-goal ?task-1 (achieve (entity-picked-up ?object-1)))
            (task-goal ?task-2 (achieve (entity-picked-up ?object-2)))
            (thnot (== ?task-1 ?task-2))
            (optimized-action-location ?object-1 ?object-2 ?optimized-location))'
"$RPL" trace "$out/fixed.jsonl" "$query" --gsm "$DATA/reach-left.gsm.json" \
  --gsm "$DATA/reach-right.gsm.json" >"$out/q.txt" || fail "the Listing 1 query exited $?"
[ "$(wc -l <"$out/q.txt")" -eq 2 ] || fail "expected both orders of the two cups: $(cat "$out/q.txt")"
grep -q ':arms ((cup-1 :left) (cup-2 :right))' "$out/q.txt" || fail "no arms: $(cat "$out/q.txt")"
echo "all rpl arplace checks passed"
