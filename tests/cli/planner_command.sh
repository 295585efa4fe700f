#!/usr/bin/env bash
# rpl plan end to end: the paper's plan is transformed (flaw found, rule applied, faster), the
# transformed plan file projects exactly as the planner did, the report is written, a user's own
# flaw and rule in their plan file are used; a malformed rule is an error naming file:line, a
# rule whose code fails to run is rejected and the plan kept, bad usage exits 2.
set -u
RPL=$1
ROOT=$2
WORLD=$ROOT/examples/worlds/kitchen.rpl
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$RPL" plan "$ROOT/examples/pick-two-cups.rpl" --world "$WORLD" --seeds 4 \
  --out "$out/two-cups.rpl" --report "$out/report.json" >"$out/plan.txt" 2>"$out/err" ||
  fail "rpl plan exited $?: $(cat "$out/plan.txt" "$out/err")"
grep -q "^  flaw unoptimized-locations at tasks 4 10 " "$out/plan.txt" || fail "no flaw: $(cat "$out/plan.txt")"
grep -q "^  applied merge-pick-up-locations: mean " "$out/plan.txt" || fail "not applied: $(cat "$out/plan.txt")"
before=$(sed -n 's/^best: mean [0-9.]* s (\([0-9.]*\) s before).*/\1/p' "$out/plan.txt")
after=$(sed -n 's/^best: mean \([0-9.]*\) s (.*/\1/p' "$out/plan.txt")
[ -n "$before" ] && [ -n "$after" ] || fail "no best line: $(cat "$out/plan.txt")"
awk -v b="$before" -v a="$after" 'BEGIN { exit !(b > 45 && a < 40 && a < b) }' ||
  fail "not faster: $before s before, $after s after"
grep -q "^+(replace-task-code" "$out/plan.txt" || fail "no diff printed"
grep -q '"stopped":"no-improvement"' "$out/report.json" || fail "report: $(head -c 300 "$out/report.json")"
grep -q '"applied":"merge-pick-up-locations"' "$out/report.json" || fail "report names no rule"

# The written plan projects, seed by seed, to the durations the planner measured.
first=$(sed -n 's/.*"best":{"mean-duration":[0-9.]*,"success-rate":[0-9.]*,"durations":\[\([0-9.]*\),.*/\1/p' \
  "$out/report.json")
[ -n "$first" ] || fail "no durations in the report"
"$RPL" run "$out/two-cups.rpl" --world "$WORLD" --seed 1 >"$out/run.txt" 2>/dev/null ||
  fail "the transformed plan does not run: $(cat "$out/run.txt")"
ran=$(sed -n 's/^pick-two-cups: succeeded after \([0-9.]*\) s .*/\1/p' "$out/run.txt")
awk -v r="$ran" -v f="$first" 'BEGIN { d = r - f; exit !(d < 0.01 && d > -0.01) }' ||
  fail "rpl run gives $ran s, the planner measured $first s"

# A user's own flaw and rule, in their plan file.
"$RPL" plan "$ROOT/examples/fetch-cup.rpl" --world "$WORLD" --seeds 3 >"$out/user.txt" 2>/dev/null ||
  fail "fetch-cup: $?"
grep -q "^  applied skip-drive-before-pick-up: " "$out/user.txt" || fail "user rule: $(cat "$out/user.txt")"

# A malformed rule: an error naming its place.
cat >"$out/bad-rule.rpl" <<'PLAN'
(def-top-level-plan noop () nil)
(def-transformation-rule broken
  :fixes no-such-flaw
  :input ((?t (achieve ?g)))
  :output ((?t nil)))
PLAN
"$ROOT/tests/cli/expect_exit.sh" 1 "bad-rule.rpl:2:1: .*def-transformation-rule broken: no-such-flaw is not a behaviour flaw class" \
  "$RPL" plan "$out/bad-rule.rpl" --world "$WORLD" >/dev/null || fail "malformed rule"

# A rule whose new code cannot run is rejected, and the plan is kept.
cat >"$out/breaks.rpl" <<'PLAN'
(def-top-level-plan fetch ()
  (achieve `(robot-at ,(a location (pose '(0.0 -1.2 1.5708)))))
  (let ((cup (perceive (an object (type cup) (name cup-1)))))
    (achieve `(entity-picked-up ,cup))))
(def-behavior-flaw a-drive :specializes performance-flaw
  :flaw (task-goal ?drive (achieve (robot-at ?place))))
(def-transformation-rule break-it :fixes a-drive
  :input ((?drive (achieve (robot-at ?place))))
  :output ((?drive (no-such-function ?place))))
PLAN
"$RPL" plan "$out/breaks.rpl" --world "$WORLD" --seeds 2 --out "$out/kept.rpl" >"$out/breaks.txt" 2>&1 ||
  fail "a rejected rule made rpl plan fail: $(cat "$out/breaks.txt")"
grep -q "rule break-it on a-drive at task 2: rejected: its code fails to run (seed 1): .*no-such-function" \
  "$out/breaks.txt" || fail "no rejection: $(cat "$out/breaks.txt")"
grep -q "^the plan is unchanged" "$out/breaks.txt" || fail "the plan changed"
cmp -s "$out/breaks.rpl" "$out/kept.rpl" || fail "the kept plan differs from the original"

# Usage.
"$ROOT/tests/cli/expect_exit.sh" 2 "no --world given" "$RPL" plan "$ROOT/examples/pick-two-cups.rpl" \
  >/dev/null || fail "no world"
"$ROOT/tests/cli/expect_exit.sh" 2 "--seeds needs a whole number" "$RPL" plan \
  "$ROOT/examples/pick-two-cups.rpl" --world "$WORLD" --seeds 0 >/dev/null || fail "bad seeds"
"$ROOT/tests/cli/expect_exit.sh" 1 "cannot read" "$RPL" plan "$out/none.rpl" --world "$WORLD" \
  >/dev/null || fail "missing plan file"
echo "all rpl plan (planner) checks passed"
