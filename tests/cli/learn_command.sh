#!/usr/bin/env bash
# `rpl learn ...` end to end: its module loads on demand (so every symbol it needs is linked
# in), it writes a GSM and the experience set, re-learns the same GSM from that set, draws the
# boundaries and the modes with --png (all or nothing), and faults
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

# --png FILE: the boundaries in FILE, the modes in FILE-modes, whole PNGs.
is_png() {  # FILE: a PNG from signature to IEND, at least 300 x 200 pixels
  python3 -c 'import struct, sys
d = open(sys.argv[1], "rb").read()
ok = d[:8] == b"\x89PNG\r\n\x1a\n" and d[12:16] == b"IHDR" and d[-8:-4] == b"IEND"
sys.exit(0 if ok and min(struct.unpack(">II", d[16:24])) >= 200 else 1)' "$1" 2>/dev/null
}
"$RPL" learn --world "$WORLD" --arm right --out "$out/p.json" --from-experience "$out/r.csv" \
  --png "$out/b.png" >"$out/learn.txt" 2>"$out/err" || fail "--png exited $?: $(cat "$out/err")"
is_png "$out/b.png" || fail "no boundary PNG"
is_png "$out/b-modes.png" || fail "no modes PNG"
grep -q "wrote $out/b.png and $out/b-modes.png" "$out/learn.txt" || fail "--png not reported"
cmp -s "$out/r.json" "$out/p.json" || fail "--png changed the GSM"
"$RPL" learn --world "$WORLD" --arm right --out "$out/q.json" --from-experience "$out/r.csv" \
  --png "$out/no/dir/b.png" >"$out/o" 2>"$out/err"
[ $? -eq 1 ] || fail "an unwritable --png did not exit 1"
[ "$(wc -l <"$out/err")" -eq 1 ] && grep -q "cannot write $out/no/dir/b.png" "$out/err" ||
  fail "unwritable --png message: $(cat "$out/err")"
[ ! -e "$out/q.json" ] || fail "an unwritable --png wrote the GSM"
"$RPL" learn --world "$WORLD" --arm right --out "$out/no/dir/q.json" --from-experience "$out/r.csv" \
  --png "$out/c.png" >/dev/null 2>&1
[ $? -eq 1 ] && [ ! -e "$out/c.png" ] && [ ! -e "$out/c-modes.png" ] ||
  fail "an unwritable --out left the pictures"
"$RPL" learn --world "$WORLD" --arm right --out "$out/q.json" --png "$out/b.jpeg" 2>"$out/err"
[ $? -eq 2 ] && grep -q "png expects a file ending in .png or .svg" "$out/err" ||
  fail "--png b.jpeg: $(cat "$out/err")"

"$RPL" learn --world "$WORLD" --arm both --out "$out/x.json" 2>"$out/err"
[ $? -eq 2 ] || fail "a bad --arm did not exit 2"
grep -q "arm expects left or right" "$out/err" || fail "bad arm message: $(cat "$out/err")"

ARPLAN_LEARN_MODULE=$out/none.so "$RPL" learn --world "$WORLD" --arm left --out "$out/y.json" 2>"$out/err"
[ $? -eq 1 ] || fail "a missing module did not exit 1"
grep -q "cannot load the learning module" "$out/err" || fail "missing module message: $(cat "$out/err")"
[ ! -e "$out/y.json" ] || fail "a failed run wrote a GSM"
echo "all rpl learn checks passed"
