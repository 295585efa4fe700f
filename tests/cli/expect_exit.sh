#!/usr/bin/env bash
# Runs a command and passes only when it exits with exactly STATUS and its output (stdout and
# stderr together) matches the extended regular expression PATTERN. ctest's WILL_FAIL accepts
# any non-zero status, and PASS_REGULAR_EXPRESSION ignores the status altogether.
# usage: expect_exit.sh STATUS PATTERN COMMAND [ARG...]
set -u
expected=$1
pattern=$2
shift 2
output=$("$@" 2>&1)
status=$?
printf '%s\n' "$output"
if [ "$status" != "$expected" ]; then
  echo "FAIL: exit status $status, expected $expected: $*"
  exit 1
fi
if ! printf '%s\n' "$output" | grep -qE -- "$pattern"; then
  echo "FAIL: output does not match /$pattern/: $*"
  exit 1
fi
