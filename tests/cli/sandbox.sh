#!/usr/bin/env bash
# `rpl --sandbox` through the program itself: every native rpl reports as touching files
# (load and use-world among them) is refused with the one error, and the error is the same for
# a file that exists and one that does not, so a sandboxed program learns nothing about either.
set -u
RPL=$1
EXISTING=$2
fail() { echo "FAIL: $*"; exit 1; }

names=$("$RPL" --sandbox -e '(%file-system-natives)') || fail "(%file-system-natives) exited $?"
for expected in load use-world; do
  [[ " ${names//[()]/} " == *" $expected "* ]] || fail "$expected is not among $names"
done
for name in ${names//[()]/}; do
  for file in "$EXISTING" /no/such/file; do
    err=$("$RPL" --sandbox -e "($name \"$file\")" 2>&1 >/dev/null)
    status=$?
    [ $status -eq 1 ] || fail "($name \"$file\") exited $status"
    [ "$err" = "-e:1:1: error: $name: file access is disabled in the sandbox" ] ||
      fail "($name \"$file\") said: $err"
  done
done
echo "all rpl sandbox checks passed"
