#!/usr/bin/env bash
# Sets up what is missing, builds evermap, and runs the current main jobs on
# the shipped data: `evermap rawlog info` on every rawlog in rawlogs/, and a
# FreMEn model of the real office door (train on a week, predict the next two
# days), with text on the terminal and JSON reports and the model in out/demo/.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

evermap_setup
dir="$EVERMAP_ROOT/build"
evermap_build_target() {
  local generator=()
  command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
  [ -f "$dir/CMakeCache.txt" ] || cmake -S "$EVERMAP_ROOT" -B "$dir" "${generator[@]}" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  log "building evermap (-j$EVERMAP_JOBS)"
  cmake --build "$dir" -j "$EVERMAP_JOBS" --target evermap_cli
}
evermap_build_target

evermap="$dir/bin/evermap"
out="$EVERMAP_ROOT/out/demo"
mkdir -p "$out"
for rawlog in "$EVERMAP_ROOT"/rawlogs/*.rawlog; do
  name=$(basename "$rawlog" .rawlog)
  echo
  "$evermap" rawlog info "$rawlog"
  "$evermap" rawlog info --quiet --json -o "$out/$name.json" "$rawlog"
done
door="$EVERMAP_ROOT/tests/data/door-1hz"
echo
"$evermap" spectral fit --input "$door/week.txt" --sample-period 1 --kind uniform --order 2 \
  -o "$out/door.fre"
"$evermap" spectral info --model "$out/door.fre"
echo
"$evermap" spectral eval --train "$door/week.txt" --test "$door/day8.txt" --test "$door/day9.txt" \
  --sample-period 1 --kind uniform --orders 0-4
"$evermap" spectral eval --quiet --json --train "$door/week.txt" --test "$door/day8.txt" \
  --test "$door/day9.txt" --sample-period 1 --kind uniform --orders 0-4 >"$out/door_eval.json"
echo
log "demo done: outputs in $out/"
ls -1 "$out"
