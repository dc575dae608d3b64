#include "map_update_common.h"

#include <ostream>

#include "evermap/core/error.h"
#include "evermap/core/time.h"
#include "evermap/map/map_bundle.h"
#include "evermap/vision/angles.h"

namespace evermap::app {

FileLock LockForUpdate(const std::string& bundle, bool wait, AppContext& ctx) {
  FileLockOptions options;
  options.wait = wait;
  options.on_wait = [&](const std::string& holder) {
    ctx.logger.Warn(bundle + " is locked by " + holder + "; waiting for it (--wait)");
  };
  return map::LockBundle(bundle, options);
}

vision::EquirectCamera CheckUpdateConfig(const MapConfig& config, const map::HybridMap& map,
                                         const std::string& ini, const std::string& map_path,
                                         AppContext& ctx) {
  const vision::EquirectCamera camera = MapCamera(map, map_path);
  if (config.camera && !(*config.camera == camera)) {
    ctx.logger.Warn("[vision_camera] differs from the map's camera; using the map's");
  }
  const vision::DetectorKind detector = map.nodes.begin()->second.static_view.detector();
  if (config.features.detector != detector) {
    throw ConfigError(ini + " [vision_features] detector: differs from the detector the map " + map_path +
                      " was built with");
  }
  if (!(config.pipeline.memory == map.memory_options)) {
    ctx.logger.Warn("[memory] differs from the map's memory options; the map's are used");
  }
  return camera;
}

nlohmann::json DayUpdateJson(const map::DayUpdate& d, int64_t teach_day) {
  nlohmann::json jd;
  jd["day"] = d.day;
  jd["day_since_teach"] = d.day - teach_day + 1;
  jd["skipped"] = d.skipped;
  jd["views"] = d.views;
  jd["localised"] = d.localised;
  nlohmann::json nodes = nlohmann::json::array();
  for (const map::NodeUpdate& n : d.nodes) {
    const map::DayRecord& r = n.record;
    nodes.push_back({{"node", n.node},
                     {"time", FormatIsoUtc(r.view_time)},
                     {"matches", r.adaptive_matches},
                     {"static_matches", r.static_matches},
                     {"yaw_deg", vision::RadToDeg(r.yaw_rad)},
                     {"views_used", n.views_used},
                     {"matched_stored", n.matched_stored},
                     {"added", r.added},
                     {"promoted", r.promoted},
                     {"forgotten", r.forgotten},
                     {"ltm", r.ltm_size},
                     {"stm", r.stm_size}});
  }
  jd["nodes"] = nodes;
  return jd;
}

void PrintDayUpdate(std::ostream& out, const nlohmann::json& d, const std::string& prefix) {
  out << prefix << "day " << d["day_since_teach"].get<int64_t>() << " (" << d["views"].get<int>()
      << " panoramas): ";
  if (d["skipped"].get<bool>()) {
    out << "already applied, skipped (not counted again)\n";
    return;
  }
  out << d["localised"].get<int>() << " localised, " << d["nodes"].size() << " nodes updated\n";
  for (const auto& n : d["nodes"]) {
    out << "  node " << n["node"].get<int>() << ": " << n["matches"].get<int>() << " matches ("
        << n["static_matches"].get<int>() << " static), added " << n["added"].get<int>() << ", promoted "
        << n["promoted"].get<int>() << ", forgotten " << n["forgotten"].get<int>() << "; LTM "
        << n["ltm"].get<int>() << ", STM " << n["stm"].get<int>() << "\n";
  }
}

}  // namespace evermap::app
