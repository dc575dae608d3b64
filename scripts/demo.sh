#!/usr/bin/env bash
# Sets up what is missing, builds evermap, and runs its main job on the
# shipped defaults, then the rest of the demo.
#
# Main job: Dayoub et al.'s episodic navigation experiment in the simulated
# office - a teach run builds the 10-node map, then two robots (static teach
# views vs the adaptive STM/LTM memory, updated every night) drive the route
# closed loop by visual heading 38 times over 8 weeks; the report
# (report.md with plots, runs.csv, summary.json) goes to out/episodic/.
#
# Then, on the shipped rawlogs: teach a map from rawlogs/teach.rawlog, apply
# the day-2 and day-29 route runs as daily updates, localise the day-29
# panoramas with static and adaptive views, export the map (PNG, .3Dscene,
# JSON), drive the route closed loop with each kind of view (and the
# open-loop heading of the run); `evermap rawlog info` on every rawlog in
# rawlogs/; a FreMEn model of the real office door (train on a week, predict
# the next two days); the simulated office (floor plan, 3D scene, panoramas
# on a Tuesday morning and a Tuesday night, a short patrol rawlog); and
# relative pose between two rendered panoramas. Outputs in out/demo/.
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

# ---- main job: the episodic experiment (static vs adaptive map, 8 weeks) ----
episodic="$EVERMAP_ROOT/out/episodic"
echo
"$evermap" experiment episodic --world "$EVERMAP_ROOT/ini/worlds/office.ini" --start 2026-11-02 \
  --weeks 8 --runs 38 --ini "$EVERMAP_ROOT/ini/map.ini" --navigation-ini "$EVERMAP_ROOT/ini/navigation.ini" \
  --sim-ini "$EVERMAP_ROOT/ini/sim.ini" -o "$episodic"
log "episodic experiment: $episodic/report.md (runs.csv, summary.json, PNG plots)"

out="$EVERMAP_ROOT/out/demo"
mkdir -p "$out"

# ---- the hybrid map with adaptive spherical views on the shipped rawlogs ---
map="$out/office.evmap"
map_ini="$EVERMAP_ROOT/ini/map.ini"
echo
"$evermap" map build --rawlog "$EVERMAP_ROOT/rawlogs/teach.rawlog" --ini "$map_ini" -o "$map"
"$evermap" map build --quiet --rawlog "$EVERMAP_ROOT/rawlogs/teach.rawlog" --ini "$map_ini" \
  -o "$map" --json >"$out/map_build.json"
for day in route_day2 route_day29; do
  echo
  "$evermap" map update --map "$map" --rawlog "$EVERMAP_ROOT/rawlogs/$day.rawlog" --ini "$map_ini"
done
echo
for mode in static adaptive; do
  "$evermap" localise --quiet --map "$map" --rawlog "$EVERMAP_ROOT/rawlogs/route_day29.rawlog" \
    --ini "$map_ini" --mode "$mode" --csv "$out/localise_day29_$mode.csv" | tail -n 1
done
for format in png 3dscene json; do
  ext=$format
  [ "$format" = 3dscene ] && ext=3Dscene
  "$evermap" map export --map "$map" --format "$format" -o "$out/office_map.$ext"
done
echo "(after two updates the day's new features are still in STM: with n = 3 STM stages they reach"
echo " the LTM on the 4th update; tests/map/test_pipeline_sim.cpp runs 10 days)"
log "map: $map (bundle), $out/map_build.json, $out/localise_day29_*.csv, $out/office_map.*"

# ---- visual teach & repeat: the route driven closed loop by visual heading --
for mode in static adaptive; do
  echo
  "$evermap" navigate --map "$map" --route 0..9 --sim "$EVERMAP_ROOT/ini/worlds/office.ini" \
    --start 2026-12-01T10:00 --mode "$mode" --ini "$map_ini" --sim-ini "$EVERMAP_ROOT/ini/sim.ini" \
    --navigation-ini "$EVERMAP_ROOT/ini/navigation.ini" --taught "$EVERMAP_ROOT/rawlogs/teach.rawlog" \
    --csv "$out/navigate_$mode.csv" --png "$out/navigate_$mode.png" --record "$out/navigate_$mode.rawlog"
done
"$evermap" heading --map "$map" --rawlog "$out/navigate_adaptive.rawlog" --route 0..9 --ini "$map_ini" \
  --navigation-ini "$EVERMAP_ROOT/ini/navigation.ini" --csv "$out/heading_adaptive.csv" | tail -n 2
log "navigation: $out/navigate_{static,adaptive}.{png,csv,rawlog}, $out/heading_adaptive.csv"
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
"$evermap" sim world --world "$EVERMAP_ROOT/ini/worlds/office.ini" --at 2026-11-03T10:00 \
  --export "$out/office.3Dscene" --plan "$out/office_plan.png"
"$evermap" sim events --world "$EVERMAP_ROOT/ini/worlds/office.ini" --from 2026-11-03T09:00 \
  --to 2026-11-03T10:00 | tail -n 6
for at in 2026-11-03T10:00 2026-11-03T22:00; do
  "$evermap" sim render --world "$EVERMAP_ROOT/ini/worlds/office.ini" --at "$at" --pose 6.5,4.5,0 \
    -o "$out/pano_${at//:/}.png" --rgbd "$out/rgbd_${at//:/}.png"
done
"$evermap" sim render --world "$EVERMAP_ROOT/ini/worlds/office.ini" --at 2026-11-04T15:00 \
  --pose 7.3,4.7,35 -o "$out/pano_moved.png"
echo
# Relative pose between the Tuesday-morning view and one 0.83 m away, 35 deg
# to the left, a day later (truth: yaw +35 deg).
"$evermap" vision match "$out/pano_2026-11-03T1000.png" "$out/pano_moved.png" \
  --ini "$EVERMAP_ROOT/ini/vision.ini"
echo
patrol_ini="$out/patrol_sample.ini"
printf '[sim_record]\npatrol_period_min = 240\n' >"$patrol_ini"
"$evermap" sim record --world "$EVERMAP_ROOT/ini/worlds/office.ini" --scenario patrol \
  --start 2026-11-03T00:00 --ini "$patrol_ini" -o "$out/patrol_sample.rawlog"
echo
log "demo done: outputs in $out/"
ls -1 "$out"
