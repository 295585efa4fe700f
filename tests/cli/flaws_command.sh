#!/usr/bin/env bash
# rpl flaws and the REPL's :flaws end to end: the paper's Listing 1, loaded verbatim from a
# user's file, finds its flaw in a saved projection of pick-two-cups in the kitchen and in the
# REPL's last run; a user's classes; the errors of bad definitions (with file:line), of a bad
# trace file, and of bad usage.
set -u
RPL=$1
ROOT=$2
WORLD=$ROOT/examples/worlds/kitchen.rpl
LISTING=$ROOT/tests/conformance/data/listing-1.rpl
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$RPL" run "$ROOT/examples/pick-two-cups.rpl" --world "$WORLD" --trace "$out/run.jsonl" \
  >"$out/run.txt" || fail "run exited $?: $(cat "$out/run.txt")"

"$RPL" flaws "$out/run.jsonl" --plan "$LISTING" >"$out/f.txt" 2>"$out/err" ||
  fail "rpl flaws exited $?: $(cat "$out/err")"
head -1 "$out/f.txt" | grep -qx "unoptimized-locations < performance-flaw < undetected-flaw < behavior-flaw" ||
  fail "no Listing 1 flaw first: $(cat "$out/f.txt")"
grep -qx "  tasks: 4 10" "$out/f.txt" || fail "not one flaw about both pick-ups: $(cat "$out/f.txt")"
[ "$(grep -c "^unoptimized-locations" "$out/f.txt")" -eq 1 ] || fail "the symmetric answer was kept"
grep -q "^  ?optimized-location = (:pose (.*) :probability 1.0 :arms ((cup-1 :left) (cup-2 :right)))$" \
  "$out/f.txt" || fail "no joint place bound: $(cat "$out/f.txt")"

# The shipped definitions find it without a file too; --class keeps to one branch.
"$RPL" flaws "$out/run.jsonl" | cmp -s - "$out/f.txt" || fail "the shipped Listing 1 differs"
[ "$("$RPL" flaws "$out/run.jsonl" --class detected-flaw)" = "no behaviour flaws" ] ||
  fail "--class detected-flaw found flaws"

# A user's class below the shipped ones comes first, being more specific.
cat >"$out/mine.rpl" <<'PLAN'
(def-behavior-flaw slow-pick-up :specializes performance-flaw)
(def-behavior-flaw second-pick-up
  :specializes slow-pick-up
  :flaw (task-goal ?task (achieve (entity-picked-up cup-2))))
PLAN
"$RPL" flaws "$out/run.jsonl" --plan "$out/mine.rpl" >"$out/f.txt" || fail "with mine.rpl: $?"
[ "$(grep -v '^ ' "$out/f.txt" | tr '\n' '|')" = \
  "second-pick-up < slow-pick-up < performance-flaw < undetected-flaw < behavior-flaw|unoptimized-locations < performance-flaw < undetected-flaw < behavior-flaw|" ] ||
  fail "classes out of order: $(cat "$out/f.txt")"

# Bad definitions name their file:line:col.
printf '\n\n(def-behavior-flaw slow :specializes no-such-flaw)\n' >"$out/parent.rpl"
"$RPL" flaws "$out/run.jsonl" --plan "$out/parent.rpl" >/dev/null 2>"$out/err"
[ $? -eq 1 ] || fail "an unknown parent did not exit 1"
grep -qF "$out/parent.rpl:3:1: error: def-behavior-flaw slow: the parent no-such-flaw is not a behaviour flaw class" \
  "$out/err" || fail "unknown parent: $(cat "$out/err")"
printf '(def-behavior-flaw odd\n  :specializes collision-flaw\n  :flaw (and (occurs ?e ?t) 7))\n' >"$out/query.rpl"
"$RPL" flaws "$out/run.jsonl" --plan "$out/query.rpl" >/dev/null 2>"$out/err"
[ $? -eq 1 ] || fail "a malformed query did not exit 1"
grep -qF "$out/query.rpl:1:1: error: def-behavior-flaw odd: a malformed :flaw query: 7 is not a goal" \
  "$out/err" || fail "malformed query: $(cat "$out/err")"

# A trace that cannot be read, and bad usage.
printf '{"arplan-trace": 1}\nnot json\n' >"$out/bad.jsonl"
"$RPL" flaws "$out/bad.jsonl" >/dev/null 2>"$out/err"
[ $? -eq 1 ] && grep -qF "$out/bad.jsonl:2:" "$out/err" || fail "bad trace: $(cat "$out/err")"
"$RPL" flaws "$out/none.jsonl" >/dev/null 2>"$out/err"
[ $? -eq 1 ] && grep -q "cannot open" "$out/err" || fail "missing trace: $(cat "$out/err")"
"$RPL" flaws >/dev/null 2>&1
[ $? -eq 2 ] || fail "no trace file should be a usage error"
"$RPL" flaws "$out/run.jsonl" --plan >/dev/null 2>&1
[ $? -eq 2 ] || fail "--plan without a file should be a usage error"
"$RPL" flaws "$out/run.jsonl" --bogus >/dev/null 2>&1
[ $? -eq 2 ] || fail "an unknown option should be a usage error"
"$RPL" flaws --help | grep -q "usage: rpl flaws" || fail "no --help"

# The REPL: :flaws before any run, then after a projection of the same plan.
printf '%s\n' ":flaws" "(use-world \"$WORLD\")" "(load \"$LISTING\")" \
  "(load \"$ROOT/examples/pick-two-cups.rpl\")" "(pick-two-cups)" ":flaws" ":flaws collision-flaw" |
  "$RPL" >"$out/repl.txt" 2>"$out/err" || fail "the REPL exited $?: $(cat "$out/err")"
grep -qx "no top-level plan has run yet" "$out/repl.txt" || fail ":flaws before a run"
grep -qx "unoptimized-locations < performance-flaw < undetected-flaw < behavior-flaw" \
  "$out/repl.txt" || fail ":flaws found no Listing 1 flaw: $(cat "$out/repl.txt")"
grep -qx "no behaviour flaws" "$out/repl.txt" || fail ":flaws collision-flaw found flaws"
echo "all rpl flaws checks passed"
