#!/usr/bin/env bash
# Ctrl-C at the REPL during a long projection: SIGINT sent to rpl while it projects a plan
# that would run forever (two tasks looping, one perceiving through the simulator's process
# module, each inside an unwind-protect). Back at the prompt the run's tasks have evaporated
# with their cleanups run, and the next plan (pick-two-cups) gives the same result and the same
# simulated time as in a REPL that was never interrupted: the world was reset for it.
# The REPL reads a FIFO here (no terminal), which takes the same SIGINT path as a terminal's
# Ctrl-C (cli/repl.cpp's handler, then Interpreter::interrupt).
set -u
RPL=$1
ROOT=$2
out=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$ROOT" || fail "no $ROOT"

setup='(use-world "examples/worlds/kitchen.rpl")
(load "examples/pick-two-cups.rpl")
(defvar *cleanups* nil)'
next_plan='(list (pick-two-cups) (sim-time))'

# The plan's result in a REPL that is never interrupted.
printf '%s\n%s\n' "$setup" "$next_plan" | "$RPL" >"$out/fresh.txt" 2>&1 ||
  fail "the uninterrupted REPL exited $?: $(cat "$out/fresh.txt")"
expected=$(tail -1 "$out/fresh.txt")
[[ $expected == "(#<designator"* ]] || fail "no plan result: $(cat "$out/fresh.txt")"

mkfifo "$out/in"
"$RPL" <"$out/in" >"$out/repl.txt" 2>&1 &
pid=$!
exec 3>"$out/in"
printf '%s\n' "$setup" >&3
printf '%s\n' '(top-level (par (unwind-protect (loop (perceive (an object (type cup) (name cup-1))))
                     (push :perceiver-cleaned-up *cleanups*))
   (unwind-protect (progn (format t "projecting~%") (finish-output) (loop (wait-duration 1)))
     (push :waiter-cleaned-up *cleanups*))))' >&3
for _ in $(seq 100); do
  grep -q projecting "$out/repl.txt" && break
  sleep 0.1
done
grep -q projecting "$out/repl.txt" || fail "the long projection did not start: $(cat "$out/repl.txt")"
sleep 0.5  # well inside the loop
kill -INT "$pid"
printf '%s\n' '(sort (mapcar (function symbol-name) *cleanups*) (function string<))' \
  '(list (cdr (first (task-tree)))
        (notany (lambda (e) (member (cdr e) (quote (:created :running :suspended)))) (task-tree)))' \
  "$next_plan" ':quit' >&3
exec 3>&-
wait "$pid"
status=$?
pid=
[ $status -eq 0 ] || fail "the REPL exited $status: $(cat "$out/repl.txt")"
grep -q "interrupted at t=.* s of the plan: its tasks evaporated" "$out/repl.txt" ||
  fail "no interruption reported: $(cat "$out/repl.txt")"
grep -qx '("perceiver-cleaned-up" "waiter-cleaned-up")' "$out/repl.txt" ||
  fail "the cleanups did not both run: $(cat "$out/repl.txt")"
grep -qx '(:evaporated t)' "$out/repl.txt" ||
  fail "the root did not evaporate, or a task still runs: $(cat "$out/repl.txt")"
[ "$(tail -1 "$out/repl.txt")" = "$expected" ] ||
  fail "the next plan differs: got $(tail -1 "$out/repl.txt"), expected $expected"
echo "all rpl REPL interrupt checks passed"
