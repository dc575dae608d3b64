// `evermap live --mode update`: the daily memory update fed by the live
// stream (map/daily_update_stream.h), so the map is updated as `evermap map
// update` would update it over the recording.
//
// Contract:
//  - Construction locks the bundle (LockForUpdate, map_bundle.h "Writers and
//    readers") and holds the lock until destruction, so a concurrent `map
//    update` (or a second `live --mode update`) of the same bundle is refused
//    with LockedError; then it loads the bundle and checks the configuration
//    against it as `map update` does (CheckUpdateConfig).
//  - Add(): every panorama is localised against the adaptive views of the map
//    as updated so far. Days are [map_update] day_boundary_h to
//    day_boundary_h (UTC) on the panoramas' own stamps: the first panorama of
//    a later day first applies the open day's update (the "night").
//  - Finish() (the end of the stream: every sensor ended, or SIGINT/SIGTERM)
//    applies the open day.
//  - Every applied day is saved at once (SaveBundle: atomic, so a stop at any
//    moment leaves the previous or the new map, loadable) and reported: the
//    lines of `map update` prefixed "update ", then "saved <map>"; with
//    --json-lines also one object {"event": "update", "at": "boundary" |
//    "exit", "map", "saved", "start" (the day's first instant, ISO UTC),
//    "nodes_updated", "added", "promoted", "forgotten" (sums over the nodes),
//    and the fields of `map update --json`'s day: "day", "day_since_teach",
//    "skipped", "views", "localised", "nodes"}.
//  - A day already applied to the map is reported skipped and not saved; a
//    run without panoramas saves nothing (the bundle stays byte-identical).
//    A panorama of a day whose update has already been applied in this run
//    (it arrived late) is localised but not used, with a warning.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

#include "app_context.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/map/keyframe.h"
#include "evermap/map/localiser.h"
#include "evermap/vision/equirect_camera.h"
#include "map_input.h"

namespace evermap::app {

class LiveUpdate {
 public:
  // Where each update is reported; `json_lines` may be null.
  struct Output {
    std::ostream* text = nullptr;
    std::ostream* json_lines = nullptr;
  };

  // IoError if the bundle is missing; LockedError if another writer holds it
  // (with `wait`, waits for it instead); the errors of LoadBundle and
  // CheckUpdateConfig.
  LiveUpdate(const std::string& map_path, const std::string& map_ini, const MapConfig& config, bool wait,
             Output output, AppContext& ctx);
  ~LiveUpdate();
  LiveUpdate(const LiveUpdate&) = delete;
  LiveUpdate& operator=(const LiveUpdate&) = delete;

  const map::HybridMap& map() const;  // as updated so far
  const vision::EquirectCamera& camera() const;

  // The panorama's localisation against the adaptive views (after the day
  // it closed, if any, was applied, saved and reported).
  map::LocaliseResult Add(map::Keyframe keyframe);
  // Applies, saves and reports the open day, if any.
  void Finish();

  // Summary line: "updates: 2 days applied, 0 skipped; office.evmap saved 2
  // times" (or "... office.evmap unchanged"), with ", N late panoramas not
  // used" after "skipped" when some arrived after their day's update.
  std::string Summary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evermap::app
