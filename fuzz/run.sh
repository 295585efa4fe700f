#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan+UBSan) and runs each in turn.
#   fuzz/run.sh [SECONDS [HARNESS...]]   fuzz each harness (all by default) for SECONDS (600)
#   fuzz/run.sh --replay                 run every input in fuzz/regressions/ once
# New corpus entries go to a scratch copy (BUILD/corpus-NAME), so the committed seeds stay
# small; crashes go to BUILD/artifacts/. BUILD is build-fuzz, or $ARPLAN_FUZZ_BUILD.
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
build="${ARPLAN_FUZZ_BUILD:-$root/build-fuzz}"
all=(reader eval plan prolog trace world)

# What each harness's inputs look like: the dictionary, and the longest input worth trying
# (a golden trace is up to 17 kB; Lisp, Prolog and world files stay small).
declare -A dict=([reader]=lisp [eval]=lisp [plan]=plan [prolog]=prolog [trace]=trace [world]=world)
declare -A max_len=([reader]=4096 [eval]=4096 [plan]=4096 [prolog]=4096 [trace]=20000 [world]=4096)

# The world harness needs the simulator layer, which fuzz builds configured before it had
# left out: such a build is configured again with it. -O1 with line tables only compiles
# faster than -O2 -g, and stack traces still name file:line.
if [[ ! -f "$build/build.ninja" ]] || grep -q '^ARPLAN_BUILD_SIM:BOOL=OFF' "$build/CMakeCache.txt"; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DARPLAN_FUZZ=ON -DARPLAN_BUILD_SIM=ON \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG"
fi
cmake --build "$build" -j2 --target "${all[@]/%/_fuzzer}"

if [[ "${1:-}" == "--replay" ]]; then
  status=0
  for h in "${all[@]}"; do
    dir="$root/fuzz/regressions/$h"
    [[ -d "$dir" ]] || continue
    for input in "$dir"/*; do
      [[ -f "$input" ]] || continue
      if "$build/bin/${h}_fuzzer" -rss_limit_mb=2048 -timeout=10 "$input" >"$build/replay.log" 2>&1; then
        echo "ok    $h/$(basename "$input")"
      else
        echo "FAIL  $h/$(basename "$input")  (log: $build/replay.log)"
        cp "$build/replay.log" "$build/replay-$h-$(basename "$input").log"
        status=1
      fi
    done
  done
  exit $status
fi

seconds="${1:-600}"
shift || true
harnesses=("$@")
[[ ${#harnesses[@]} -gt 0 ]] || harnesses=("${all[@]}")
mkdir -p "$build/artifacts"
status=0
for h in "${harnesses[@]}"; do
  [[ -n "${dict[$h]:-}" ]] || { echo "fuzz/run.sh: no harness '$h' (have: ${all[*]})" >&2; exit 2; }
  scratch="$build/corpus-$h"
  mkdir -p "$scratch"
  log="$build/fuzz-$h.log"
  extra=()
  # Known classes of eval hang and memory blow-up (see regressions/) would otherwise end the
  # run at the first one: fork mode records them as artifacts and goes on; crashes still stop.
  [[ "$h" == eval ]] && extra=(-fork=1 -ignore_timeouts=1 -ignore_ooms=1)
  # The eval and plan harnesses reuse one interpreter, so an input's garbage outlives it and
  # libFuzzer's per-input leak check (a whole-heap LeakSanitizer scan after any input that
  # allocated more than it freed) would run after nearly every input; leaks are still
  # reported when the process (in fork mode, each child) exits.
  [[ "$h" == eval || "$h" == plan ]] && extra+=(-detect_leaks=0)
  echo "== ${h}_fuzzer for ${seconds}s (log: $log)"
  before=$(ls "$build/artifacts" | wc -l)
  # The scratch corpus comes first: libFuzzer writes new inputs only into the first directory.
  if ! "$build/bin/${h}_fuzzer" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
      -max_len="${max_len[$h]}" -print_final_stats=1 -dict="$root/fuzz/${dict[$h]}.dict" \
      "${extra[@]}" -artifact_prefix="$build/artifacts/$h-" "$scratch" "$root/fuzz/corpus/$h" \
      >"$log" 2>&1; then
    status=1
    echo "   stopped on a failure: $(grep -m1 -E 'ERROR|runtime error' "$log" || true)"
  fi
  if grep -q 'stat::number_of_executed_units' "$log"; then
    execs=$(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}')
    rate=$(grep -m1 'stat::average_exec_per_sec' "$log" | awk '{print $2}')
  else  # fork mode: the count from the last "#N: cov: ..." status line, over the whole run
    execs=$(grep -E '^#[0-9]+: cov:' "$log" | tail -1 | sed -E 's/^#([0-9]+):.*/\1/')
    rate=$(( ${execs:-0} / seconds ))
  fi
  echo "   executions: ${execs:-?}  exec/s: ${rate:-?}  scratch corpus: $(ls "$scratch" | wc -l)" \
    " new artifacts: $(( $(ls "$build/artifacts" | wc -l) - before ))"
done
exit $status
