#!/usr/bin/env bash
# `rpl sim ...` end to end: the module loads on demand, each subcommand does its job, and
# faults (a bad world file, a missing module) end in a clear message and exit status 1.
set -u
RPL=$1
WORLD=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$RPL" sim render --world "$WORLD" --png "$out/k.png" --path 0.05,-0.47,1.5708 >"$out/render.json" ||
  fail "render exited $?"
[ "$(head -c 8 "$out/k.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "render wrote no PNG"
grep -q '"path_length"' "$out/render.json" || fail "render printed no path length"

"$RPL" sim scenario --world "$WORLD" --robot -0.15,-0.45 --cup -0.2,0.1 --arm left >"$out/s.json" ||
  fail "scenario exited $?"
grep -q '"success":true' "$out/s.json" || fail "a cup straight ahead at the edge is not grasped: $(cat "$out/s.json")"

"$RPL" sim sweep --world "$WORLD" --cup -0.2,0.1 --arm right --png "$out/r.png" --csv "$out/r.csv" \
  >"$out/sweep.json" || fail "sweep exited $?"
[ "$(wc -l <"$out/r.csv")" -gt 4900 ] || fail "sweep CSV has too few rows"

printf '(world w (room :min (-2 -2) :max (2 2))\n (table t :pose (0 0 0) :size (1 1 0.75))\n (cup c :on t :at (0.9 0)))\n' >"$out/bad.rpl"
"$RPL" sim render --world "$out/bad.rpl" --png "$out/x.png" 2>"$out/err"
[ $? -eq 1 ] || fail "a bad world did not exit 1"
grep -q "bad.rpl:3:2: cup 'c' is off its support" "$out/err" || fail "bad world message: $(cat "$out/err")"
[ ! -e "$out/x.png" ] || fail "a failed render left a picture behind"

ARPLAN_SIM_MODULE=$out/none.so "$RPL" sim render --world "$WORLD" --png "$out/y.png" 2>"$out/err"
[ $? -eq 1 ] || fail "a missing module did not exit 1"
grep -q "cannot load the simulator module" "$out/err" || fail "missing module message: $(cat "$out/err")"
echo "all rpl sim checks passed"
