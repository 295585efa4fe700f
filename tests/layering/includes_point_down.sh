#!/usr/bin/env bash
# The layers of ../shared/DESIGN.md, floor by floor, lowest first: a folder's C++ may include
# its own floor and the floors below, never one above (higher layers register into lower ones).
set -u
SOURCE=$1
floors=(draw runtime stdlib embedding reasoning/prolog plans sim learning reasoning/planner cli)
status=0
for ((i = 0; i < ${#floors[@]}; i++)); do
  dir=$SOURCE/${floors[i]}
  [ -d "$dir" ] || continue
  for ((j = i + 1; j < ${#floors[@]}; j++)); do
    up=${floors[j]}
    # reasoning/prolog/ is not inside reasoning/planner/, so a prefix match is exact enough.
    hits=$(grep -rnE "#include \"$up/" "$dir" --include='*.cpp' --include='*.hpp' 2>/dev/null)
    if [ -n "$hits" ]; then
      echo "FAIL: ${floors[i]}/ includes $up/, a floor above it:"
      echo "$hits" | sed "s#^$SOURCE/#  #"
      status=1
    fi
  done
done
[ $status -eq 0 ] && echo "every include points down"
exit $status
