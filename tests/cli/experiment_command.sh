#!/usr/bin/env bash
# `rpl experiment ...` end to end through the learning module: both experiments print their
# tables and write their plots, from any directory; bad arguments exit 2 and bad files 1,
# writing nothing.
set -u
RPL=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$out"

"$RPL" experiment joint-distance --samples 20 --png "$out/jd.png" >"$out/jd.txt" 2>"$out/err" ||
  fail "joint-distance exited $?: $(cat "$out/err")"
[ "$(grep -c '^  [0-9]* cm ' "$out/jd.txt")" -eq 9 ] || fail "not 9 distances: $(cat "$out/jd.txt")"
grep -q "threshold 0.85" "$out/jd.txt" || fail "no threshold line: $(cat "$out/jd.txt")"
head -c 8 "$out/jd.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || fail "jd.png is no PNG"

"$RPL" experiment pla4man-vs-fixed --episodes 12 --sigmas 0,0.05 --png "$out/pf.svg" \
  >"$out/pf.txt" 2>"$out/err" || fail "pla4man-vs-fixed exited $?: $(cat "$out/err")"
[ "$(grep -c ' cm  .* %  .* %' "$out/pf.txt")" -eq 2 ] || fail "not 2 levels: $(cat "$out/pf.txt")"
grep -q "FIXED stands at" "$out/pf.txt" || fail "no FIXED offset: $(cat "$out/pf.txt")"
grep -q "<svg" "$out/pf.svg" || fail "pf.svg is no SVG"

"$RPL" experiment 2>/dev/null; [ $? -eq 2 ] || fail "no experiment named did not exit 2"
"$RPL" experiment nonsense 2>"$out/err"; [ $? -eq 2 ] || fail "an unknown experiment did not exit 2"
grep -q "unknown experiment 'nonsense'" "$out/err" || fail "unknown experiment: $(cat "$out/err")"
"$RPL" experiment pla4man-vs-fixed --sigmas 0,-1 2>"$out/err"; [ $? -eq 2 ] || fail "a negative sigma did not exit 2"
"$RPL" experiment joint-distance --gsm "$out/missing.json" --png "$out/x.png" 2>"$out/err"
[ $? -eq 1 ] || fail "a missing GSM did not exit 1"
grep -q "missing.json" "$out/err" || fail "the missing GSM is not named: $(cat "$out/err")"
[ ! -e "$out/x.png" ] || fail "a failed run wrote its plot"
"$RPL" experiment joint-distance --png "$out/nodir/x.png" >/dev/null 2>"$out/err"
[ $? -eq 1 ] || fail "an unwritable plot did not exit 1"
echo "all rpl experiment checks passed"
