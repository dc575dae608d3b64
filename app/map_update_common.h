// What `evermap map update` and `evermap live --mode update` share: the
// bundle lock held for the whole load-modify-save (map_bundle.h, "Writers
// and readers"), the checks of the configuration against the map, and the
// report of one applied day (JSON object and text lines). Wiring only.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "app_context.h"
#include "evermap/core/file_lock.h"
#include "evermap/map/daily_update.h"
#include "evermap/map/hybrid_map.h"
#include "map_input.h"

namespace evermap::app {

// map::LockBundle; with `wait`, a warning naming the holder before blocking.
// LockedError (exit 1) when another writer holds it and !wait.
FileLock LockForUpdate(const std::string& bundle, bool wait, AppContext& ctx);

// The configuration an update runs with, against the map it updates:
// ConfigError when [vision_features] detector differs from the map's
// (naming `ini` and `map_path`); warnings when [vision_camera] or [memory]
// differ (the map's are used). Returns the map's camera.
vision::EquirectCamera CheckUpdateConfig(const MapConfig& config, const map::HybridMap& map,
                                         const std::string& ini, const std::string& map_path,
                                         AppContext& ctx);

// One day of an update as `map update --json` lists it: day,
// day_since_teach (teach day = 1), skipped, views, localised and one object
// per updated node (node, time, matches, static_matches, yaw_deg,
// views_used, matched_stored, added, promoted, forgotten, ltm, stm).
nlohmann::json DayUpdateJson(const map::DayUpdate& day, int64_t teach_day);

// The text lines of one day of DayUpdateJson (`map update` prints them),
// the first one starting with `prefix`:
//   <prefix>day 2 (39 panoramas): 39 localised, 10 nodes updated
//     node 1: 250 matches (240 static), added 12, promoted 3, forgotten 0; LTM 300, STM 40
void PrintDayUpdate(std::ostream& out, const nlohmann::json& day, const std::string& prefix = "");

}  // namespace evermap::app
