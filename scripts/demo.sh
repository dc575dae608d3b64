#!/usr/bin/env bash
# Sets up what is missing, builds evermap, and runs the current main job on
# the shipped data: `evermap rawlog info` on every rawlog in rawlogs/, with a
# text summary on the terminal and JSON reports in out/demo/.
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
echo
log "demo done: JSON reports in $out/"
ls -1 "$out"/*.json
