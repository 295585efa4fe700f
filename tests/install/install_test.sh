#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then the example hosts, copied out of the tree,
# configured with find_package(arplan CONFIG REQUIRED) against that prefix alone, built and run;
# and the installed rpl finds the simulator and pictures modules installed beside it.
set -u
BUILD=$1
SOURCE=$2
CXX=$3
LAUNCHER=$4
WITH_SIM=$5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
prefix=$tmp/prefix

cmake --install "$BUILD" --prefix "$prefix" >"$tmp/install.log" 2>&1 ||
  fail "cmake --install: $(tail -5 "$tmp/install.log")"
for f in include/arplan/embedding/interpreter.hpp include/arplan/runtime/runtime.hpp \
         include/arplan/plans/plan_runtime.hpp include/arplan/learning/arplace.hpp \
         lib/cmake/arplan/arplanConfig.cmake bin/rpl lib/arplan/libarplan_pictures_module.so; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done

build_host() {  # NAME PROGRAM EXPECTED-OUTPUT
  cp -r "$SOURCE/examples/$1" "$tmp/src-$1"
  cmake -S "$tmp/src-$1" -B "$tmp/build-$1" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER="$CXX" ${LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER="$LAUNCHER"} \
    -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/$1.log" 2>&1 || fail "configuring $1: $(tail -20 "$tmp/$1.log")"
  cmake --build "$tmp/build-$1" >>"$tmp/$1.log" 2>&1 || fail "building $1: $(tail -30 "$tmp/$1.log")"
  if grep -q -- "$SOURCE" "$tmp/build-$1/build.ninja"; then
    fail "$1 was built with paths into the source tree"
  fi
  "$tmp/build-$1/$2" >"$tmp/$1.out" 2>&1 || fail "$2 exited $?: $(cat "$tmp/$1.out")"
  grep -qF "$3" "$tmp/$1.out" || fail "$2 printed: $(cat "$tmp/$1.out")"
}
build_host embed embed_example "(* 6 7) = 42"
build_host embed-plans embed_plans_example "visit-two-tables took 18.0 s of simulated time"
build_host embed-arplace embed_arplace_example "both cups: stand at"

if [ "$WITH_SIM" = ON ]; then
  out=$(env -u ARPLAN_SIM_MODULE "$prefix/bin/rpl" -e "(use-world \"$SOURCE/examples/worlds/kitchen.rpl\")" 2>&1)
  [ "$out" = t ] || fail "the installed rpl did not load its simulator module: $out"
fi
env -u ARPLAN_PICTURES_MODULE "$prefix/bin/rpl" arplace --cup -0.2,0.1 --png "$tmp/map.png" \
  >"$tmp/arplace.out" 2>&1 || fail "the installed rpl arplace --png: $(cat "$tmp/arplace.out")"
head -c 4 "$tmp/map.png" | grep -q PNG || fail "the installed rpl arplace wrote no PNG"
echo "all install checks passed"
