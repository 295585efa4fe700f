#!/usr/bin/env bash
# `rpl learn ...` end to end: its module loads on demand (so every symbol it needs is linked
# in), it writes a GSM and the experience set, re-learns the same GSM from that set, and faults
# (a usage error, a missing module) end in a clear message and their exit status.
set -u
RPL=$1
WORLD=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$RPL" learn --world "$WORLD" --arm right --episodes 60 --seed 5 --out "$out/r.json" \
  --experience "$out/r.csv" >"$out/learn.txt" 2>"$out/err" || fail "learn exited $?: $(cat "$out/err")"
grep -q "SVM error, 66/33 split" "$out/learn.txt" || fail "no statistics: $(cat "$out/learn.txt")"
grep -q '"format": "arplan-gsm"' "$out/r.json" || fail "no GSM written"
[ "$(grep -c '^[0-9]' "$out/r.csv")" -eq 720 ] || fail "the experience set has not 12 x 60 episodes"

"$RPL" learn --world "$WORLD" --arm right --out "$out/again.json" --from-experience "$out/r.csv" \
  >/dev/null 2>"$out/err" || fail "re-learning exited $?: $(cat "$out/err")"
cmp -s "$out/r.json" "$out/again.json" || fail "re-learning from the experience set gave another GSM"

"$RPL" learn --world "$WORLD" --arm both --out "$out/x.json" 2>"$out/err"
[ $? -eq 2 ] || fail "a bad --arm did not exit 2"
grep -q "arm expects left or right" "$out/err" || fail "bad arm message: $(cat "$out/err")"

ARPLAN_LEARN_MODULE=$out/none.so "$RPL" learn --world "$WORLD" --arm left --out "$out/y.json" 2>"$out/err"
[ $? -eq 1 ] || fail "a missing module did not exit 1"
grep -q "cannot load the learning module" "$out/err" || fail "missing module message: $(cat "$out/err")"
[ ! -e "$out/y.json" ] || fail "a failed run wrote a GSM"
echo "all rpl learn checks passed"
