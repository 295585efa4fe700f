#!/usr/bin/env bash
# rpl run, rpl trace and rpl test end to end: a projected run's summary, trace and task tree;
# a query over the saved trace; golden tests that pass, that catch a changed trace and say
# where, that catch a missing golden file, and --update refused under CI.
set -u
RPL=$1
ROOT=$2
WORLD=$ROOT/examples/worlds/kitchen.rpl
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$RPL" run "$ROOT/examples/pick-two-cups.rpl" --world "$WORLD" --trace "$out/run.jsonl" \
  --dot "$out/run.dot" >"$out/run.txt" || fail "run exited $?: $(cat "$out/run.txt")"
grep -q "pick-two-cups: succeeded after" "$out/run.txt" || fail "no outcome line"
grep -q "(goal (achieve (entity-picked-up cup-2)))" "$out/run.txt" || fail "no task table"
head -1 "$out/run.jsonl" | grep -q '"arplan-trace": 1' || fail "no trace header"
grep -q "digraph task_tree" "$out/run.dot" || fail "no DOT file"

"$RPL" trace "$out/run.jsonl" '(task-goal ?t (achieve (entity-picked-up ?o)))' >"$out/q.txt" ||
  fail "trace query exited $?"
[ "$(wc -l <"$out/q.txt")" -eq 2 ] || fail "expected two pick-up goals: $(cat "$out/q.txt")"
"$RPL" trace "$out/run.jsonl" '(task-outcome ?t :failed)' >"$out/q.txt"
[ $? -eq 1 ] && grep -q false "$out/q.txt" || fail "a query without answers should print false, exit 1"

"$RPL" run "$ROOT/examples/pick-two-cups.rpl" --world "$out/none.rpl" 2>"$out/err"
[ $? -eq 1 ] && grep -q "cannot open" "$out/err" || fail "a missing world: $(cat "$out/err")"
"$RPL" run "$ROOT/examples/pick-two-cups.rpl" 2>"$out/err"
[ $? -eq 2 ] || fail "run without --world should be a usage error"

mkdir "$out/golden"
cp "$ROOT/tests/golden/try-all.rpl" "$ROOT/tests/golden/try-all.trace.jsonl" "$out/golden/"
sed -i 's|^;; world: .*|;; world: '"$WORLD"'|' "$out/golden/try-all.rpl"
"$RPL" test "$out/golden" >"$out/t.txt" || fail "an unchanged golden test failed: $(cat "$out/t.txt")"
sed -i '5s/"t": [0-9.]*/"t": 99.000000/' "$out/golden/try-all.trace.jsonl"
"$RPL" test "$out/golden" >"$out/t.txt"
[ $? -eq 1 ] || fail "a changed golden trace did not fail"
grep -q "first difference at line 5" "$out/t.txt" || fail "no diverging line: $(cat "$out/t.txt")"
rm "$out/golden/try-all.trace.jsonl"
"$RPL" test "$out/golden" >"$out/t.txt"
[ $? -eq 1 ] && grep -q "no golden trace" "$out/t.txt" || fail "a missing golden file: $(cat "$out/t.txt")"
CI=1 "$RPL" test "$out/golden" --update 2>"$out/err"
[ $? -eq 2 ] && grep -q "refuses to run under CI" "$out/err" || fail "--update ran under CI"
env -u CI "$RPL" test "$out/golden" --update >/dev/null || fail "--update failed"
"$RPL" test "$out/golden" >/dev/null || fail "the updated golden trace does not match"
echo "all rpl plan command checks passed"
