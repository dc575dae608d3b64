// `evermap map build | update`: teach a map from a rawlog and apply daily
// updates to it (modules/map: teach.h, daily_update.h). Wiring only.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app_context.h"
#include "evermap/core/error.h"
#include "evermap/core/file_lock.h"
#include "evermap/core/text.h"
#include "evermap/core/time.h"
#include "evermap/map/daily_update.h"
#include "evermap/map/map_bundle.h"
#include "evermap/map/teach.h"
#include "evermap/vision/angles.h"
#include "map_input.h"
#include "source_arg.h"
#include "map_inspect_command.h"

namespace evermap::app {
namespace {

// ---- build -------------------------------------------------------------------
struct BuildArgs {
  RawlogInput rawlog;
  std::string ini;
  std::string output;
  std::string label = "PANO";
  bool json = false;
  bool wait = false;
};

// Held for the whole load-modify-save (map_bundle.h, "Writers and readers").
FileLock LockForUpdate(const std::string& bundle, bool wait, AppContext& ctx) {
  FileLockOptions options;
  options.wait = wait;
  options.on_wait = [&](const std::string& holder) {
    ctx.logger.Warn(bundle + " is locked by " + holder + "; waiting for it (--wait)");
  };
  return map::LockBundle(bundle, options);
}

void AddWaitFlag(CLI::App& cmd, bool& wait) {
  cmd.add_flag("--wait", wait,
               "If another evermap command is updating the bundle, wait for it instead of failing");
}

void RunBuild(const BuildArgs& a, AppContext& ctx) {
  map::CheckBundleReplaceable(a.output);  // before the work, not after it
  const FileLock lock = LockForUpdate(a.output, a.wait, ctx);
  const MapConfig config = LoadMapConfig(a.ini);
  io::RawlogSource source = OpenRawlog(a.rawlog);
  const map::KeyframeRead read =
      ReadKeyframes(source, a.label, config.camera, config.features, true, ctx);
  if (read.keyframes.empty()) {
    throw DataError(a.rawlog.path + ": no panoramas labelled \"" + ShownText(a.label) + "\" with odometry (" +
                    std::to_string(read.panoramas) + " panoramas, " +
                    std::to_string(read.observations) + " observations)");
  }
  map::TeachResult taught = map::Teach(read.keyframes, config.pipeline);
  taught.map.teach_source = std::filesystem::path(a.rawlog.path).filename().string();
  map::SaveBundle(taught.map, a.output);
  const map::TeachReport& r = taught.report;

  nlohmann::json j;
  j["map"] = a.output;
  j["rawlog"] = a.rawlog.path;
  j["panoramas"] = read.keyframes.size();
  j["travelled_m"] = r.travelled_m;
  j["nodes"] = taught.map.nodes.size();
  j["edges"] = {{"odometry", r.odometry_edges}, {"visual", r.visual_edges}};
  j["loop_revisits"] = r.loop_revisits;
  j["optimised"] = r.optimised;
  j["optimiser"] = r.optimiser_summary;
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& [id, node] : taught.map.nodes) {
    const evermap::Pose2D& p = taught.map.graph.poses.at(id);
    nodes.push_back({{"id", id},
                     {"time", FormatIsoUtc(node.created)},
                     {"x", p.x},
                     {"y", p.y},
                     {"yaw_deg", vision::RadToDeg(p.yaw)},
                     {"features", node.static_view.size()}});
  }
  j["node_list"] = nodes;
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "built " << a.output << ": " << taught.map.nodes.size() << " nodes from "
            << read.keyframes.size() << " panoramas, " << FormatFixed(r.travelled_m, 2)
            << " m travelled\n";
  std::cout << "edges: " << r.odometry_edges << " odometry, " << r.visual_edges << " visual; "
            << (r.optimised ? "optimised: " : "not optimised ") << r.optimiser_summary << "\n";
  for (const auto& n : nodes) {
    std::cout << "  node " << n["id"].get<int>() << "  " << n["time"].get<std::string>() << "  ("
              << FormatFixed(n["x"].get<double>(), 2) << ", " << FormatFixed(n["y"].get<double>(), 2) << ", "
              << FormatFixed(n["yaw_deg"].get<double>(), 1) << " deg)  " << n["features"].get<size_t>()
              << " features\n";
  }
}

// ---- update ------------------------------------------------------------------
struct UpdateArgs {
  std::string map;
  RawlogInput rawlog;
  std::string ini;
  std::string label = "PANO";
  bool json = false;
  bool wait = false;
};

void RunUpdate(const UpdateArgs& a, AppContext& ctx) {
  const MapConfig config = LoadMapConfig(a.ini);
  map::LocateBundle(a.map);  // a missing bundle is reported before any lock file is made
  const FileLock lock = LockForUpdate(a.map, a.wait, ctx);
  map::HybridMap hybrid = map::LoadBundle(a.map);
  const vision::EquirectCamera camera = MapCamera(hybrid, a.map);
  if (config.camera && !(*config.camera == camera)) {
    ctx.logger.Warn("[vision_camera] differs from the map's camera; using the map's");
  }
  const vision::DetectorKind detector = hybrid.nodes.begin()->second.static_view.detector();
  if (config.features.detector != detector) {
    throw ConfigError(a.ini + " [vision_features] detector: differs from the detector the map " +
                      a.map + " was built with");
  }
  if (!(config.pipeline.memory == hybrid.memory_options)) {
    ctx.logger.Warn("[memory] differs from the map's memory options; the map's are used");
  }
  io::RawlogSource source = OpenRawlog(a.rawlog);
  const map::KeyframeRead read = ReadKeyframes(source, a.label, camera, config.features, false, ctx);
  const map::UpdateResult result = map::ApplyDailyUpdate(hybrid, read.keyframes, config.pipeline);
  bool changed = false;
  for (const auto& d : result.days) changed = changed || !d.skipped;
  if (changed) map::SaveBundle(hybrid, a.map);

  const int64_t teach_day = map::DayNumber(hybrid.created, config.pipeline.update.day_boundary_h);
  nlohmann::json j;
  j["map"] = a.map;
  j["rawlog"] = a.rawlog.path;
  j["panoramas"] = read.keyframes.size();
  j["saved"] = changed;
  nlohmann::json days = nlohmann::json::array();
  for (const map::DayUpdate& d : result.days) {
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
    days.push_back(jd);
  }
  j["days"] = days;
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  for (const auto& d : days) {
    std::cout << "day " << d["day_since_teach"].get<int64_t>() << " (" << d["views"].get<int>()
              << " panoramas): ";
    if (d["skipped"].get<bool>()) {
      std::cout << "already applied, skipped (not counted again)\n";
      continue;
    }
    std::cout << d["localised"].get<int>() << " localised, " << d["nodes"].size()
              << " nodes updated\n";
    for (const auto& n : d["nodes"]) {
      std::cout << "  node " << n["node"].get<int>() << ": " << n["matches"].get<int>()
                << " matches (" << n["static_matches"].get<int>() << " static), added "
                << n["added"].get<int>() << ", promoted " << n["promoted"].get<int>()
                << ", forgotten " << n["forgotten"].get<int>() << "; LTM " << n["ltm"].get<int>()
                << ", STM " << n["stm"].get<int>() << "\n";
    }
  }
  std::cout << (changed ? "saved " + a.map : "nothing to apply; " + a.map + " unchanged") << "\n";
}

}  // namespace

void AddMapCommands(CLI::App& root, AppContext& ctx) {
  auto* map_cmd = root.add_subcommand(
      "map", "Build, update and inspect hybrid maps (adaptive spherical views)");
  map_cmd->require_subcommand(1);

  auto build = std::make_shared<BuildArgs>();
  auto* b =
      map_cmd->add_subcommand("build", "Teach: build a map from a run's panoramas and odometry");
  AddRawlogInput(*b, build->rawlog, "Teach run rawlog");
  ctx.Reads(b->get_option("--rawlog"));
  ctx.Reads(AddIniOption(*b, build->ini, "map pipeline and vision sections, e.g. ini/map.ini"));
  ctx.OwnsBundle(AddOutputOption(*b, build->output, "Map bundle directory to write (*.evmap)", true));
  AddWaitFlag(*b, build->wait);
  b->add_option("--label", build->label, "Sensor label of the panoramas")->capture_default_str();
  AddJsonFlag(*b, build->json);
  b->callback([build, &ctx] { RunBuild(*build, ctx); });

  auto update = std::make_shared<UpdateArgs>();
  auto* u = map_cmd->add_subcommand("update",
                                    "Daily update (sleep): adapt the nodes' views to a day's run");
  ctx.OwnsBundle(u->add_option("--map", update->map, "Map bundle directory (*.evmap), updated in place")
                     ->required()
                     ->type_name("DIR"));
  AddRawlogInput(*u, update->rawlog, "The day's rawlog");
  ctx.Reads(u->get_option("--rawlog"));
  ctx.Reads(AddIniOption(*u, update->ini, "map pipeline and vision sections, e.g. ini/map.ini"));
  AddWaitFlag(*u, update->wait);
  u->add_option("--label", update->label, "Sensor label of the panoramas")->capture_default_str();
  AddJsonFlag(*u, update->json);
  u->callback([update, &ctx] { RunUpdate(*update, ctx); });

  AddMapInspectCommands(*map_cmd, ctx);  // info, export (map_inspect_command.cpp)
}

}  // namespace evermap::app
