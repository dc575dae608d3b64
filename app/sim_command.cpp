// `evermap sim render | world | events` (and `record`, in
// sim_record_command.cpp): inspecting the simulated office.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "app_context.h"
#include "evermap/core/error.h"
#include "evermap/core/text.h"
#include "evermap/export/image_file.h"
#include "evermap/export/world_export.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/renderer.h"
#include "sim_common.h"

namespace evermap::app {

void AddSimRecordCommand(CLI::App& sim, AppContext& ctx);

namespace {

using exporting::WritePng;

// ---- render ----------------------------------------------------------------
struct RenderArgs {
  std::string world = "office";
  std::string at;
  std::string pose;
  std::string ini;
  std::string output;
  std::string rgbd_output;
  std::string depth_output;
};

void RunRender(const RenderArgs& a) {
  const sim::World world = LoadWorldArg(a.world);
  const SimConfig config = LoadSimConfig(a.ini);
  const sim::Pose2 pose = ParsePoseArg(a.pose);
  const Ticks t = ParseIsoUtc(a.at);
  const sim::Renderer renderer(world.SceneAt(t));
  const auto& pano = config.rig.panorama;
  // A pose far outside the world is refused naming the option (exit 1).
  renderer.CheckPose(sim::MountPose(pose, 0.0, pano.mount_height_m), "--pose " + ShownText(a.pose));
  WritePng(a.output, renderer.RenderPanorama(sim::MountPose(pose, 0.0, pano.mount_height_m), pano.Camera()));
  std::cout << "wrote " << a.output << " (" << pano.width << "x" << pano.height << " panorama)\n";
  if (!a.rgbd_output.empty() || !a.depth_output.empty()) {
    const auto& rgbd = config.rig.rgbd;
    const sim::RgbdFrame frame =
        renderer.RenderRgbd(sim::MountPose(pose, rgbd.mount_x_m, rgbd.mount_height_m), rgbd.camera, rgbd.max_range_m);
    if (!a.rgbd_output.empty()) {
      WritePng(a.rgbd_output, frame.colour);
      std::cout << "wrote " << a.rgbd_output << " (RGB-D colour)\n";
    }
    if (!a.depth_output.empty()) {
      cv::Mat mm;
      frame.depth.convertTo(mm, CV_16UC1, 1000.0);
      WritePng(a.depth_output, mm);
      std::cout << "wrote " << a.depth_output << " (RGB-D depth, 16-bit millimetres)\n";
    }
  }
}

// ---- world -----------------------------------------------------------------
struct WorldArgs {
  std::string world = "office";
  std::string at = "2026-11-03T10:00";
  std::string scene_output;
  std::string plan_output;
  bool json = false;
};

void RunWorld(const WorldArgs& a) {
  const sim::World world = LoadWorldArg(a.world);
  const Ticks t = ParseIsoUtc(a.at);
  const sim::Scene scene = world.SceneAt(t);
  if (!a.scene_output.empty()) exporting::WriteWorldScene(world, scene, a.scene_output);
  if (!a.plan_output.empty()) exporting::WriteFloorPlanPng(world, scene, a.plan_output);

  nlohmann::json places = nlohmann::json::array();
  for (const auto& p : world.places()) places.push_back({{"name", p.name}, {"x", p.xy.x()}, {"y", p.xy.y()}});
  nlohmann::json route = nlohmann::json::array();
  for (const auto& n : world.route()) route.push_back({n.xy.x(), n.xy.y()});
  const nlohmann::json j = {{"world", world.name()},
                            {"at", FormatIsoUtc(t)},
                            {"boxes", scene.boxes.size()},
                            {"floor_min", {world.floor_min().x(), world.floor_min().y()}},
                            {"floor_max", {world.floor_max().x(), world.floor_max().y()}},
                            {"places", places},
                            {"route", route}};
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "world " << world.name() << " at " << FormatIsoUtc(t) << ": " << scene.boxes.size() << " boxes, "
            << world.places().size() << " places, " << world.route().size() << "-node route\n";
  for (const auto& p : world.places()) {
    char line[160];
    std::snprintf(line, sizeof(line), "  place %-14s (%.2f, %.2f)\n", p.name.c_str(), p.xy.x(), p.xy.y());
    std::cout << line;
  }
  if (!a.scene_output.empty()) std::cout << "wrote " << a.scene_output << " (open with SceneViewer3D)\n";
  if (!a.plan_output.empty()) std::cout << "wrote " << a.plan_output << " (floor plan)\n";
}

// ---- events ----------------------------------------------------------------
struct EventsArgs {
  std::string world = "office";
  std::string from;
  std::string to;
  bool json = false;
};

void RunEvents(const EventsArgs& a) {
  const sim::World world = LoadWorldArg(a.world);
  const Ticks from = ParseIsoUtc(a.from), to = ParseIsoUtc(a.to);
  if (to <= from) throw UsageError("--to must be later than --from");
  const std::vector<sim::WorldEvent> events = world.Events(from, to);
  if (a.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& e : events) {
      j.push_back({{"time", FormatIsoUtc(e.time)}, {"object", e.object}, {"change", e.change}, {"detail", e.detail}});
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  for (const auto& e : events) {
    std::cout << FormatIsoUtc(e.time) << "  " << e.object << " " << e.change;
    if (!e.detail.empty()) std::cout << " (" << e.detail << ")";
    std::cout << "\n";
  }
  std::cout << events.size() << " events\n";
}

}  // namespace

void AddSimCommands(CLI::App& root, AppContext& ctx) {
  auto* sim = root.add_subcommand("sim", "The simulated changing office: record rawlogs, render views, inspect");
  sim->require_subcommand(1);
  AddSimRecordCommand(*sim, ctx);

  auto render = std::make_shared<RenderArgs>();
  auto* r = sim->add_subcommand("render", "Render the panorama (and RGB-D view) at a time and pose");
  ctx.Reads(r->add_option("--world", render->world, "World file or name")->capture_default_str());
  r->add_option("--at", render->at, "Time, UTC (e.g. 2026-11-03T10:00)")->required()->type_name("TIME");
  r->add_option("--pose", render->pose, "Robot pose x,y,yaw_deg")->required()->type_name("X,Y,YAW");
  ctx.Reads(AddIniOption(*r, render->ini, "[sim_*] sections"));
  ctx.Writes(AddOutputOption(*r, render->output, "Panorama PNG to write", true));
  ctx.Writes(r->add_option("--rgbd", render->rgbd_output, "Also write the RGB-D colour image (PNG)")->type_name("FILE"));
  ctx.Writes(
      r->add_option("--depth", render->depth_output, "Also write the RGB-D depth (16-bit PNG, mm)")->type_name("FILE"));
  r->callback([render] { RunRender(*render); });

  auto world = std::make_shared<WorldArgs>();
  auto* w = sim->add_subcommand("world", "Describe the world; export it as a .3Dscene and a floor plan");
  ctx.Reads(w->add_option("--world", world->world, "World file or name")->capture_default_str());
  w->add_option("--at", world->at, "Time of the exported state, UTC")->capture_default_str()->type_name("TIME");
  ctx.Writes(w->add_option("--export", world->scene_output, "MRPT 3D scene to write (.3Dscene)")->type_name("FILE"));
  ctx.Writes(w->add_option("--plan", world->plan_output, "Floor plan PNG to write")->type_name("FILE"));
  AddJsonFlag(*w, world->json);
  w->callback([world] { RunWorld(*world); });

  auto events = std::make_shared<EventsArgs>();
  auto* e = sim->add_subcommand("events", "List the ground-truth changes in a time interval");
  e->add_option("--world", events->world, "World file or name")->capture_default_str();
  e->add_option("--from", events->from, "Start, UTC")->required()->type_name("TIME");
  e->add_option("--to", events->to, "End (exclusive), UTC")->required()->type_name("TIME");
  AddJsonFlag(*e, events->json);
  e->callback([events] { RunEvents(*events); });
}

}  // namespace evermap::app
