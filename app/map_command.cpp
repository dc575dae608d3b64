// `evermap map build | update`: teach a map from a rawlog and apply daily
// updates to it (modules/map: teach.h, daily_update.h). The run comes from
// --rawlog FILE or --live INI (source_arg.h): a signal ends a live input, then
// the map is taught / updated from what was received and saved atomically.
// Wiring only.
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
#include "map_inspect_command.h"
#include "map_update_common.h"
#include "source_arg.h"

namespace evermap::app {
namespace {

// ---- build -------------------------------------------------------------------
struct BuildArgs {
  SourceInput input;
  std::string ini;
  std::string output;
  std::string label = "PANO";
  bool json = false;
  bool wait = false;
};

void AddWaitFlag(CLI::App& cmd, bool& wait) {
  cmd.add_flag("--wait", wait,
               "If another evermap command is updating the bundle, wait for it instead of failing");
}

void RunBuild(const BuildArgs& a, AppContext& ctx) {
  map::CheckBundleReplaceable(a.output);  // before the work, not after it
  const FileLock lock = LockForUpdate(a.output, a.wait, ctx);
  const MapConfig config = LoadMapConfig(a.ini);
  InputSource source = OpenSource(a.input, ctx);
  const map::KeyframeRead read =
      ReadKeyframes(source.get(), a.label, config.camera, config.features, true, ctx);
  source.EndOfInput(ctx);
  if (read.keyframes.empty()) {
    throw DataError(source.Name() + ": no panoramas labelled \"" + ShownText(a.label) + "\" with odometry (" +
                    std::to_string(read.panoramas) + " panoramas, " +
                    std::to_string(read.observations) + " observations)");
  }
  map::TeachResult taught = map::Teach(read.keyframes, config.pipeline);
  taught.map.teach_source = std::filesystem::path(source.rawlog_path()).filename().string();
  map::SaveBundle(taught.map, a.output);
  const map::TeachReport& r = taught.report;

  nlohmann::json j;
  j["map"] = a.output;
  j["rawlog"] = source.rawlog_path();
  if (source.live()) j["live"] = a.input.live;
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
  SourceInput input;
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
  const vision::EquirectCamera camera = CheckUpdateConfig(config, hybrid, a.ini, a.map, ctx);
  InputSource source = OpenSource(a.input, ctx);
  const map::KeyframeRead read = ReadKeyframes(source.get(), a.label, camera, config.features, false, ctx);
  source.EndOfInput(ctx);
  const map::UpdateResult result = map::ApplyDailyUpdate(hybrid, read.keyframes, config.pipeline);
  bool changed = false;
  for (const auto& d : result.days) changed = changed || !d.skipped;
  if (changed) map::SaveBundle(hybrid, a.map);

  const int64_t teach_day = map::DayNumber(hybrid.created, config.pipeline.update.day_boundary_h);
  nlohmann::json j;
  j["map"] = a.map;
  j["rawlog"] = source.rawlog_path();
  if (source.live()) j["live"] = a.input.live;
  j["panoramas"] = read.keyframes.size();
  j["saved"] = changed;
  nlohmann::json days = nlohmann::json::array();
  for (const map::DayUpdate& d : result.days) days.push_back(DayUpdateJson(d, teach_day));
  j["days"] = days;
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  for (const auto& d : days) PrintDayUpdate(std::cout, d);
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
  AddSourceInput(*b, build->input, "Teach run rawlog", ctx);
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
  AddSourceInput(*u, update->input, "The day's rawlog", ctx);
  ctx.Reads(AddIniOption(*u, update->ini, "map pipeline and vision sections, e.g. ini/map.ini"));
  AddWaitFlag(*u, update->wait);
  u->add_option("--label", update->label, "Sensor label of the panoramas")->capture_default_str();
  AddJsonFlag(*u, update->json);
  u->callback([update, &ctx] { RunUpdate(*update, ctx); });

  AddMapInspectCommands(*map_cmd, ctx);  // info, export (map_inspect_command.cpp)
}

}  // namespace evermap::app
