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

# Positions given on the command line get the world file's checks: an error that names the
# option and says what is wrong, exit status 1, and no JSON, picture or CSV.
bad_position() {  # expected-message, then the command's arguments
  local want=$1
  shift
  rm -f "$out/p.png" "$out/p.csv"
  "$RPL" sim "$@" >"$out/p.json" 2>"$out/err"
  local status=$?
  [ $status -eq 1 ] || fail "sim $*: exited $status, not 1"
  grep -qF -- "$want" "$out/err" || fail "sim $*: message $(cat "$out/err")"
  [ ! -s "$out/p.json" ] || fail "sim $*: printed $(cat "$out/p.json")"
  [ ! -e "$out/p.png" ] && [ ! -e "$out/p.csv" ] || fail "sim $*: left a file behind"
}
bad_position "--cup 9,9: cup 'cup-1' is off its support 'table-1'" \
  sweep --world "$WORLD" --cup 9,9 --arm left --png "$out/p.png" --csv "$out/p.csv"
bad_position "--cup -1,-1: cup 'cup-1' is off its support 'table-1'" \
  sweep --world "$WORLD" --cup -1,-1 --arm left --png "$out/p.png"
bad_position "--cup 0.79,0.1: cup 'cup-1' is off its support 'table-1'" \
  sweep --world "$WORLD" --cup 0.79,0.1 --arm left --png "$out/p.png"
bad_position "--cup 0.2,0.85: cup 'cup-2' is off its support 'table-1'" \
  sweep --world "$WORLD" --cup 0.2,0.85 --cup-name cup-2 --arm left --png "$out/p.png"
bad_position "--cup 9,9: cup 'cup-1' is off its support 'table-1'" \
  scenario --world "$WORLD" --robot -0.15,-0.45 --cup 9,9
bad_position "--robot 5,0: the robot at (5, 0) is not on the room's floor" \
  scenario --world "$WORLD" --robot 5,0 --cup -0.2,0.1
bad_position "--robot 0,0.4: the robot at (0, 0.4) would stand inside 'table-1'" \
  scenario --world "$WORLD" --robot 0,0.4 --cup -0.2,0.1
bad_position "--robot 1.4,-0.6,0: the robot at (1.4, -0.6) would stand inside 'chair-1'" \
  scenario --world "$WORLD" --robot 1.4,-0.6,0 --cup -0.2,0.1
bad_position "--estimate 9,0: the estimate (9, 0) is not in the room" \
  scenario --world "$WORLD" --robot -0.15,-0.45 --cup -0.2,0.1 --estimate 9,0
bad_position "--path 9,9: the goal (9, 9) is not on the room's floor" \
  render --world "$WORLD" --png "$out/p.png" --path 9,9
bad_position "--path 1.4,-0.6: the goal (1.4, -0.6) would stand inside 'chair-1'" \
  render --world "$WORLD" --png "$out/p.png" --path 1.4,-0.6

# A believed position off the table is a wrong belief, not a wrong input: the grasp misses.
"$RPL" sim scenario --world "$WORLD" --robot -0.15,-0.45 --cup -0.2,0.1 --estimate -0.2,-0.3 \
  >"$out/s.json" || fail "scenario with an estimate off the table exited $?"
grep -q '"success":false' "$out/s.json" || fail "a grasp at a wrong estimate succeeded: $(cat "$out/s.json")"

ARPLAN_SIM_MODULE=$out/none.so "$RPL" sim render --world "$WORLD" --png "$out/y.png" 2>"$out/err"
[ $? -eq 1 ] || fail "a missing module did not exit 1"
grep -q "cannot load the simulator module" "$out/err" || fail "missing module message: $(cat "$out/err")"
echo "all rpl sim checks passed"
