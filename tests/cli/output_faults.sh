#!/usr/bin/env bash
# Every file rpl writes (rpl run --trace/--dot, rpl sim --png, rpl arplace --png/--csv, rpl
# plan --out/--report) into a place it cannot write: a directory that does not exist, a "directory"
# that is a regular file (ENOTDIR: unlike permission bits this also stops root, as CI runs),
# and a full disk, stood in for by a file-size limit of 0 (ulimit -f 0: writes fail with EFBIG;
# rpl ignores SIGXFSZ, so the limit must not kill it). Each is one clear error naming the file,
# exit status 1, an existing file of that name unchanged, no temporary file left beside it, and
# the command's other outputs still written.
set -u
RPL=$1
ROOT=$2
WORLD=$ROOT/examples/worlds/kitchen.rpl
DATA=$ROOT/tests/conformance/data
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

mkdir "$out/full"
touch "$out/regular-file"

# check WHAT NAME CMD...: CMD (with @FILE@ standing for the output file, named NAME) against
# each of the three faults.
check() {
  local what=$1 name=$2
  shift 2
  local target err status
  for fault in missing not-a-directory full; do
    case $fault in
      missing) target=$out/no/such/dir/$name ;;
      not-a-directory) target=$out/regular-file/$name ;;
      full) target=$out/full/$name; printf 'the old file\n' >"$target" ;;
    esac
    local args=()
    for a in "$@"; do args+=("${a//@FILE@/$target}"); done
    if [ $fault = full ]; then
      err=$( (ulimit -f 0; "$RPL" "${args[@]}" 2>&1 >/dev/null) )
    else
      err=$("$RPL" "${args[@]}" 2>&1 >/dev/null)
    fi
    status=$?
    [ $status -eq 1 ] || fail "$what, $fault: exit status $status, expected 1: $err"
    [[ $err == *"$target"* ]] || fail "$what, $fault: the error does not name $target: $err"
    case $fault in
      missing) [[ $err == *"No such file or directory"* ]] || fail "$what, $fault: $err" ;;
      not-a-directory) [[ $err == *"Not a directory"* ]] || fail "$what, $fault: $err" ;;
      full)
        [[ $err == *"File too large"* ]] || fail "$what, $fault: $err"
        [ "$(cat "$target")" = "the old file" ] || fail "$what, $fault: the old file was changed"
        [ "$(ls "$out/full")" = "$name" ] || fail "$what, $fault: left behind: $(ls "$out/full")"
        rm "$target" ;;
    esac
  done
}

PLAN=$ROOT/examples/pick-two-cups.rpl
check "rpl run --trace" t.jsonl run "$PLAN" --world "$WORLD" --trace @FILE@
check "rpl run --dot" t.dot run "$PLAN" --world "$WORLD" --dot @FILE@
check "rpl sim render --png" k.png sim render --world "$WORLD" --png @FILE@
check "rpl sim render --png (SVG)" k.svg sim render --world "$WORLD" --png @FILE@
check "rpl arplace --png" m.png arplace --cup 0,0.1 --gsm "$DATA/circle-left.gsm.json" \
  --gsm "$DATA/circle-right.gsm.json" --png @FILE@
check "rpl arplace --csv" m.csv arplace --cup 0,0.1 --gsm "$DATA/circle-left.gsm.json" \
  --gsm "$DATA/circle-right.gsm.json" --csv @FILE@
check "rpl plan --out" new.rpl plan "$PLAN" --world "$WORLD" --seeds 1 --max-iterations 1 --out @FILE@
check "rpl plan --report" r.json plan "$PLAN" --world "$WORLD" --seeds 1 --max-iterations 1 \
  --report @FILE@

# One output that cannot be written loses none of the others: the DOT file is still written.
"$RPL" run "$PLAN" --world "$WORLD" --trace "$out/no/dir/t.jsonl" --dot "$out/t.dot" \
  >/dev/null 2>"$out/err"
[ $? -eq 1 ] && grep -q "digraph task_tree" "$out/t.dot" ||
  fail "an unwritable --trace lost the --dot file: $(cat "$out/err")"
echo "all rpl output fault checks passed"
