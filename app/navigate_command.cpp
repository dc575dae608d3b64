// `evermap navigate`: one closed-loop route run by visual heading, either of
// the simulated robot in-process, scored against ground truth
// (eval/sim_navigation.h), or with --live of a robot-base plugin driven with
// the panoramas of live sensors (navigate_live.h); and `evermap heading`:
// the same route guide open loop over a recorded run
// (navigation/route_guide.h). Wiring only.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app_context.h"
#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/core/progress.h"
#include "evermap/core/text.h"
#include "evermap/core/time.h"
#include "evermap/eval/sim_navigation.h"
#include "evermap/eval/taught_path.h"
#include "evermap/export/world_export.h"
#include "evermap/io/rawlog_source.h"
#include "evermap/io/rawlog_writer.h"
#include "evermap/map/map_bundle.h"
#include "evermap/navigation/navigation_config.h"
#include "evermap/vision/angles.h"
#include "map_input.h"
#include "navigate_live.h"
#include "navigation_report.h"
#include "sim_common.h"
#include "source_arg.h"

namespace evermap::app {
namespace {

struct NavigateArgs {
  std::string map;
  std::string route;
  std::string world = "office";
  std::string start;
  std::string start_pose;
  std::string mode;   // empty: [map_localise] mode
  std::string avoid;  // empty: [navigation] avoid
  std::string record;
  std::string csv;
  std::string png;
  std::string taught;
  std::string ini;
  std::string navigation_ini;
  std::string sim_ini;
  uint64_t seed = 1;
  bool json = false;
  // --live: the robot-base plugin and live sensors instead of the simulator.
  std::string live;
  std::string robot_plugin;
  std::string robot_ini;
  std::string robot_section = "robot";
  std::string label = "PANO";
  double max_panorama_age_s = 2.0;
};

LiveNavigateArgs LiveArgsOf(const NavigateArgs& a) {
  LiveNavigateArgs l;
  l.map = a.map;
  l.route = a.route;
  l.mode = a.mode;
  l.avoid = a.avoid;
  l.ini = a.ini;
  l.navigation_ini = a.navigation_ini;
  l.live = a.live;
  l.record = a.record;
  l.label = a.label;
  l.robot_plugin = a.robot_plugin;
  l.robot_ini = a.robot_ini;
  l.robot_section = a.robot_section;
  l.max_panorama_age_s = a.max_panorama_age_s;
  l.csv = a.csv;
  l.json = a.json;
  return l;
}

// The teach rawlog that holds the map's true path: --taught, or the map's
// teach source looked up beside the map, in the working directory and in
// rawlogs/.
std::string LocateTaughtRawlog(const NavigateArgs& a, const map::HybridMap& hybrid) {
  namespace fs = std::filesystem;
  if (!a.taught.empty()) return a.taught;
  if (!hybrid.teach_source.empty()) {
    const fs::path name = fs::path(hybrid.teach_source).filename();
    for (const fs::path& dir : {fs::path(a.map).parent_path(), fs::path("."), fs::path("rawlogs")}) {
      const fs::path candidate = dir / name;
      if (fs::is_regular_file(candidate)) return candidate.string();
    }
  }
  throw UsageError("--taught: give the map's teach rawlog (its ground truth scores the run); the map's teach "
                   "source \"" + Printable(hybrid.teach_source) + "\" was not found beside the map, here or in rawlogs/");
}

void RunNavigate(const NavigateArgs& a, AppContext& ctx) {
  const MapConfig map_config = LoadMapConfig(a.ini);
  const navigation::NavigationConfig nav_config = navigation::NavigationConfig::Load(a.navigation_ini);
  const SimConfig sim_config = LoadSimConfig(a.sim_ini);
  const sim::World world = LoadWorldArg(a.world);
  const map::HybridMap hybrid = map::LoadBundle(a.map);
  const vision::EquirectCamera camera = MapCamera(hybrid, a.map);

  eval::SimNavigationRequest request;
  request.route = navigation::ParseRoute(a.route, hybrid);
  request.mode = a.mode.empty() ? map_config.pipeline.localise.mode : *map::ParseViewMode(a.mode);
  request.avoid = a.avoid.empty() ? nav_config.navigator.avoid : *navigation::ParseAvoidStrategy(a.avoid);
  request.start = ParseIsoUtc(a.start);
  request.seed = a.seed;

  const std::string taught_path = LocateTaughtRawlog(a, hybrid);
  io::RawlogSource teach(taught_path, io::RawlogScanOptions{}, 0);
  const eval::TaughtPath taught = eval::ReadTaughtPath(teach, hybrid);
  const map::NodeId first = request.route.nodes.front();
  request.start_pose = a.start_pose.empty() ? eval::SeededStartPose(taught.nodes.at(first), a.seed)
                                            : ParsePoseArg(a.start_pose, "--start-pose");

  std::unique_ptr<io::RawlogWriter> writer;
  std::unique_ptr<RawlogSink> sink;
  if (!a.record.empty()) {
    writer = std::make_unique<io::RawlogWriter>(a.record);
    sink = std::make_unique<RawlogSink>(*writer);
  }
  const eval::NavigationSetup setup{hybrid, map_config.pipeline, camera, map_config.features, nav_config};
  ProgressLine progress("navigate", request.route.nodes.size(), ctx.ShowProgress(), " nodes");
  const eval::SimNavigationRun run =
      eval::RunSimNavigation(world, sim_config.rig, sim_config.record, setup, taught, request, sink.get(),
                             [&](double, size_t reached) { progress.Update(reached); });
  progress.Finish();
  if (writer) writer->Commit();

  if (!a.csv.empty()) WriteFileAtomically(a.csv, TrajectoryCsv(run));
  if (!a.png.empty()) {
    const std::string title = "route " + navigation::RouteText(request.route) + ", " +
                              std::string(map::ViewModeName(request.mode)) + " views, " + run.strategy + " avoidance, " +
                              FormatIsoUtc(request.start);
    exporting::WritePathsPng(world, world.SceneAt(request.start), RunPlanPaths(run, taught), a.png, title);
  }
  const nlohmann::json j = RunJson(run, request, world, hybrid, a.map, taught_path);
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << RunText(run, request);
    if (!a.csv.empty()) std::cout << "trajectory CSV: " << a.csv << "\n";
    if (!a.png.empty()) std::cout << "plan: " << a.png << "\n";
    if (!a.record.empty()) std::cout << "rawlog: " << a.record << "\n";
  }
  if (!run.reached_goal || !run.collisions.empty()) {
    ctx.logger.Error(run.reached_goal ? std::to_string(run.collisions.size()) + " collision(s) during the run"
                                      : "the robot did not reach the route's last node (" +
                                            std::string(navigation::RunOutcomeName(run.outcome)) +
                                            (run.reason.empty() ? "" : ": " + run.reason) + ")");
    ctx.exit_code = static_cast<int>(ExitCode::kRuntimeError);
  }
}

struct HeadingArgs {
  std::string map;
  RawlogInput rawlog;
  std::string route;
  std::string mode;
  std::string ini;
  std::string navigation_ini;
  std::string csv;
  std::string label = "PANO";
  bool json = false;
};

void RunHeading(const HeadingArgs& a, AppContext& ctx) {
  const MapConfig map_config = LoadMapConfig(a.ini);
  const navigation::NavigationConfig nav_config = navigation::NavigationConfig::Load(a.navigation_ini);
  const map::HybridMap hybrid = map::LoadBundle(a.map);
  const vision::EquirectCamera camera = MapCamera(hybrid, a.map);
  const map::ViewMode mode = a.mode.empty() ? map_config.pipeline.localise.mode : *map::ParseViewMode(a.mode);
  navigation::RouteGuide guide(hybrid, navigation::ParseRoute(a.route, hybrid),
                               mode, nav_config.guide, nav_config.heading, map_config.pipeline.localise,
                               map_config.pipeline.matching, map_config.pipeline.pose);
  io::RawlogSource source = OpenRawlog(a.rawlog);
  const map::KeyframeRead read = ReadKeyframes(source, a.label, camera, map_config.features, true, ctx);
  std::vector<navigation::GuideSample> samples;
  std::vector<navigation::Point2> odometry;
  ProgressLine progress("heading", read.keyframes.size(), ctx.ShowProgress(), " panoramas");
  for (size_t i = 0; i < read.keyframes.size(); ++i) {
    const map::Keyframe& k = read.keyframes[i];
    samples.push_back(guide.Update(k.stamp, k.odometry, k.view));
    odometry.push_back({k.odometry.x, k.odometry.y});
    progress.Update(i + 1);
    if (guide.state() == navigation::GuideState::kArrived || guide.state() == navigation::GuideState::kLost) break;
  }
  progress.Finish();
  if (!a.csv.empty()) WriteFileAtomically(a.csv, HeadingCsv(samples, guide.route()));
  if (a.json) {
    std::cout << HeadingJson(samples, guide, odometry, a.map, a.rawlog.path, mode).dump(2) << "\n";
  } else {
    std::cout << HeadingText(samples, guide, odometry, read.keyframes.size());
    if (!a.csv.empty()) std::cout << "CSV: " << a.csv << "\n";
  }
}

}  // namespace

void AddNavigationCommands(CLI::App& root, AppContext& ctx) {
  auto args = std::make_shared<NavigateArgs>();
  auto* cmd = root.add_subcommand("navigate", "Drive a taught route closed loop by visual heading (simulated robot, "
                                              "or with --live a robot-base plugin)");
  cmd->add_option("--map", args->map, "Map bundle directory (*.evmap)")->required()->type_name("DIR");
  cmd->add_option("--route", args->route, "Nodes in driving order: 0..9, 3,4,5, 0..4,7 or loop (default: every node)")
      ->type_name("R");
  cmd->add_option("--sim", args->world, "World file, or a name N for ini/worlds/N.ini")
      ->capture_default_str()
      ->type_name("W");
  auto* start = cmd->add_option("--start", args->start, "Start time, UTC (e.g. 2026-11-03T10:00); required without --live")
                    ->type_name("TIME");
  auto* start_pose = cmd->add_option(
      "--start-pose", args->start_pose,
      "True start pose x,y,yaw_deg (default: near the route's first node, seeded offset <= 0.2 m, 10 deg)")
                         ->type_name("P");
  cmd->add_option("--mode", args->mode, "Reference views: static (teach) | adaptive (LTM); default [map_localise] mode")
      ->check(CLI::IsMember({"static", "adaptive"}));
  cmd->add_option("--avoid", args->avoid, "Obstacle avoidance: paper (sonar rules) | ptg (MRPT reactive navigator); "
                                          "default [navigation] avoid")
      ->check(CLI::IsMember({"paper", "ptg"}));
  cmd->add_option("--record", args->record,
                  "Also record the run as an MRPT rawlog (with --live: the DIR of the sensors' recording, default "
                  "where [global] rawlog_prefix says)")
      ->type_name("FILE");
  cmd->add_option("--csv", args->csv, "Write the trajectory (true and odometry poses; with --live odometry) as CSV")
      ->type_name("FILE");
  auto* png =
      cmd->add_option("--png", args->png, "Draw the driven and the taught path over the floor plan")->type_name("FILE");
  auto* taught = cmd->add_option("--taught", args->taught,
                                 "The map's teach rawlog, for its ground truth (default: the map's teach source, "
                                 "looked up beside the map, here and in rawlogs/)")
                     ->type_name("FILE");
  AddIniOption(*cmd, args->ini, "map pipeline and vision sections, e.g. ini/map.ini");
  cmd->add_option("--navigation-ini", args->navigation_ini, "[navigation*] and MRPT navigator sections, e.g. "
                                                            "ini/navigation.ini (default: built-in values)")
      ->type_name("FILE");
  auto* sim_ini = cmd->add_option("--sim-ini", args->sim_ini, "[sim_*] sections, e.g. ini/sim.ini (default: built-in values)")
                     ->type_name("FILE");
  auto* seed =
      cmd->add_option("--seed", args->seed, "Seed of the start offset, odometry and sensor noise")->capture_default_str();
  AddJsonFlag(*cmd, args->json);
  auto* live = cmd->add_option("--live", args->live,
                               "Drive a real robot: the sensors of this rawlog-grabber INI (recorded as "
                               "rawlog-grabber does) give the panoramas, --robot-plugin the robot")
                   ->type_name("INI");
  auto* plugin = cmd->add_option("--robot-plugin", args->robot_plugin,
                                 "With --live: the robot-base plugin (.so, evermap/navigation/robot_plugin_abi.h)")
                     ->type_name("FILE");
  auto* robot_ini =
      cmd->add_option("--robot-ini", args->robot_ini, "With --live: the INI holding the plugin's section (default: "
                                                      "the --live file)")
          ->type_name("FILE");
  auto* robot_section = cmd->add_option("--robot-section", args->robot_section, "With --live: the plugin's section")
                            ->capture_default_str();
  auto* label = cmd->add_option("--label", args->label, "With --live: sensor label of the panoramas")
                    ->capture_default_str();
  auto* age = cmd->add_option("--max-panorama-age-s", args->max_panorama_age_s,
                              "With --live: stop the robot while the newest panorama is older than this")
                  ->capture_default_str();
  for (CLI::Option* sim_only : {start, start_pose, png, taught, sim_ini, seed, cmd->get_option("--sim")}) {
    live->excludes(sim_only);
  }
  for (CLI::Option* live_only : {plugin, robot_ini, robot_section, label, age}) live_only->needs(live);
  for (const char* input : {"--map", "--sim", "--taught", "--ini", "--navigation-ini", "--sim-ini", "--live",
                            "--robot-plugin", "--robot-ini"}) {
    ctx.Reads(cmd->get_option(input));
  }
  for (const char* output : {"--record", "--csv", "--png"}) ctx.Writes(cmd->get_option(output));
  cmd->callback([args, &ctx] {
    if (!args->live.empty()) {
      if (args->robot_plugin.empty()) throw CLI::RequiredError("--robot-plugin (with --live)");
      RunNavigateLive(LiveArgsOf(*args), ctx);
      return;
    }
    if (args->start.empty()) throw CLI::RequiredError("--start");
    RunNavigate(*args, ctx);
  });

  auto hargs = std::make_shared<HeadingArgs>();
  auto* heading = root.add_subcommand("heading", "The route guide's heading, open loop, for every panorama of a "
                                                 "recorded run");
  heading->add_option("--map", hargs->map, "Map bundle directory (*.evmap)")->required()->type_name("DIR");
  AddRawlogInput(*heading, hargs->rawlog, "Rawlog of the run (panoramas and odometry)");
  heading->add_option("--route", hargs->route, "Nodes in driving order (default: every node)")->type_name("R");
  heading->add_option("--mode", hargs->mode, "Reference views: static | adaptive; default [map_localise] mode")
      ->check(CLI::IsMember({"static", "adaptive"}));
  AddIniOption(*heading, hargs->ini, "map pipeline and vision sections, e.g. ini/map.ini");
  heading->add_option("--navigation-ini", hargs->navigation_ini, "[navigation*] sections, e.g. ini/navigation.ini")
      ->type_name("FILE");
  heading->add_option("--csv", hargs->csv, "Write the heading per panorama as CSV")->type_name("FILE");
  heading->add_option("--label", hargs->label, "Sensor label of the panoramas")->capture_default_str();
  AddJsonFlag(*heading, hargs->json);
  for (const char* input : {"--map", "--rawlog", "--ini", "--navigation-ini"}) ctx.Reads(heading->get_option(input));
  ctx.Writes(heading->get_option("--csv"));
  heading->callback([hargs, &ctx] { RunHeading(*hargs, ctx); });
}

}  // namespace evermap::app
