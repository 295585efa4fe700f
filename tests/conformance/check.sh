#!/usr/bin/env bash
# Runs one conformance program and compares it with the expectations written in it:
#   ;; => LINE      the next expected line of stdout (all of stdout must match, in order)
#   ;; exit: N      the expected exit status (default 0)
#   ;; stderr: TEXT stderr must contain TEXT
# usage: check.sh RPL FILE.rpl
set -u
rpl=$1
file=$2
expected_out=$(sed -n 's/^;; => \{0,1\}//p' "$file")
expected_exit=$(sed -n 's/^;; exit: *//p' "$file" | head -n 1)
expected_exit=${expected_exit:-0}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$(dirname "$file")" && timeout 120 "$rpl" "$(basename "$file")") >"$tmp/out" 2>"$tmp/err"
status=$?
fail=0
if [ "$status" != "$expected_exit" ]; then
  echo "FAIL $file: exit status $status, expected $expected_exit"
  fail=1
fi
if ! diff -u <(printf '%s\n' "$expected_out") "$tmp/out" >"$tmp/diff" 2>&1; then
  if [ -n "$expected_out" ] || [ -s "$tmp/out" ]; then
    echo "FAIL $file: stdout differs (expected vs actual):"
    cat "$tmp/diff"
    fail=1
  fi
fi
while IFS= read -r needle; do
  if ! grep -qF -- "$needle" "$tmp/err"; then
    echo "FAIL $file: stderr does not contain: $needle"
    fail=1
  fi
done < <(sed -n 's/^;; stderr: *//p' "$file")
if [ "$fail" != 0 ]; then
  echo "--- stderr:"
  head -c 4000 "$tmp/err"
  exit 1
fi
exit 0
