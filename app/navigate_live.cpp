#include "navigate_live.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/io/live_config.h"
#include "evermap/io/live_panorama_source.h"
#include "evermap/io/live_stop_signal.h"
#include "evermap/map/map_bundle.h"
#include "evermap/navigation/live_navigation.h"
#include "evermap/navigation/navigation_config.h"
#include "evermap/navigation/robot_plugin.h"
#include "map_input.h"
#include "navigation_report.h"

namespace evermap::app {
namespace {

void OnEvent(const io::LiveEvent& e, AppContext& ctx) {
  if (e.kind == io::LiveEvent::Kind::kEnded || e.kind == io::LiveEvent::Kind::kStalled) {
    ctx.logger.Warn(e.text);
  } else {
    ctx.logger.Info(e.text);
  }
}

}  // namespace

void RunNavigateLive(const LiveNavigateArgs& a, AppContext& ctx) {
  const MapConfig map_config = LoadMapConfig(a.ini);
  const navigation::NavigationConfig nav_config = navigation::NavigationConfig::Load(a.navigation_ini);
  const map::HybridMap hybrid = map::LoadBundle(a.map);
  const vision::EquirectCamera camera = MapCamera(hybrid, a.map);
  const navigation::Route route = navigation::ParseRoute(a.route, hybrid);
  const map::ViewMode mode = a.mode.empty() ? map_config.pipeline.localise.mode : *map::ParseViewMode(a.mode);
  const navigation::AvoidStrategy avoid =
      a.avoid.empty() ? nav_config.navigator.avoid : *navigation::ParseAvoidStrategy(a.avoid);
  io::LiveConfig live_config = io::LiveConfig::Load(a.live);
  navigation::LiveNavigationOptions loop;
  loop.control_period_s = nav_config.navigator.control_period_s;
  loop.max_run_s = nav_config.navigator.max_run_s;
  loop.max_panorama_age_s = a.max_panorama_age_s;
  if (auto e = loop.Validate()) throw UsageError("--max-panorama-age-s: " + *e);

  // Destruction runs backwards: the sensors stop (pano) before the robot is
  // destroyed and its library closed (plugin).
  navigation::RobotPlugin plugin(a.robot_plugin);
  const std::string robot_ini = a.robot_ini.empty() ? a.live : a.robot_ini;
  mrpt::nav::CRobot2NavInterface& robot = plugin.CreateRobot(robot_ini, a.robot_section);

  io::LiveStopSignal stop;
  io::LiveSourceOptions options;
  options.record_dir = a.record;
  options.stop_requested = [] { return io::LiveStopSignal::received() != 0; };
  options.report = [&ctx](const io::LiveEvent& e) { OnEvent(e, ctx); };
  io::LivePanoramaSource pano(std::move(live_config), options, a.label);

  auto guide = std::make_unique<navigation::RouteGuide>(hybrid, route, mode, nav_config.guide, nav_config.heading,
                                                        map_config.pipeline.localise, map_config.pipeline.matching,
                                                        map_config.pipeline.pose);
  auto strategy = navigation::MakeDriveStrategy(avoid, nav_config, robot, &ctx.logger);
  const std::string strategy_name(strategy->name());
  navigation::RouteNavigator navigator(std::move(guide), std::move(strategy), camera, map_config.features,
                                       nav_config.navigator);

  // Progress goes to stdout, or to stderr when stdout carries the JSON.
  std::FILE* progress = a.json ? stderr : stdout;
  const bool show = !ctx.quiet;
  if (show) {
    std::fprintf(progress, "robot plugin %s (ABI %d), [%s] of %s; recording %s\n", plugin.path().c_str(),
                 plugin.abi_version(), a.robot_section.c_str(), robot_ini.c_str(),
                 pano.source().recording().rawlog.c_str());
    std::fflush(progress);
  }
  loop.stop_requested = [] { return io::LiveStopSignal::received() != 0; };
  loop.sensors_ended = [&pano]() -> std::optional<std::string> {
    if (!pano.finished()) return std::nullopt;
    if (auto failure = pano.failure()) return *failure;
    return std::string("every sensor has ended");
  };
  bool was_stale = false;
  pano.Start();
  const navigation::LiveNavigationRun run =
      navigation::RunLiveNavigation(navigator, robot, pano, loop, [&](const navigation::LiveStep& step) {
        if (!show) return;
        if (step.stale != was_stale) {
          std::fprintf(progress, "  %.1f s  %s\n", step.wall_s,
                       step.stale ? "no fresh panorama: robot stopped until one arrives" : "panoramas again");
          was_stale = step.stale;
        }
        if (step.sample) std::fprintf(progress, "%s\n", LiveStepLine(step, route).c_str());
        std::fflush(progress);
      });
  pano.Stop();  // sensors closed, recording complete

  if (!a.csv.empty()) WriteFileAtomically(a.csv, LiveTrajectoryCsv(run));
  LiveRunInfo info;
  info.map_path = a.map;
  info.live_ini = a.live;
  info.robot_plugin = a.robot_plugin;
  info.robot_ini = robot_ini;
  info.robot_section = a.robot_section;
  info.recording = pano.source().recording().rawlog;
  info.route = route;
  info.mode = mode;
  info.strategy = strategy_name;
  info.control_period_s = loop.control_period_s;
  info.panoramas_received = pano.panoramas();
  info.panoramas_unreadable = pano.unreadable();
  if (a.json) {
    std::cout << LiveRunJson(run, info).dump(2) << "\n";
  } else {
    std::cout << LiveRunText(run, info);
    if (!a.csv.empty()) std::cout << "trajectory CSV: " << a.csv << "\n";
    std::cout << "rawlog: " << info.recording << "\n";
  }
  std::cout << std::flush;
  if (run.outcome == navigation::LiveOutcome::kInterrupted) {
    stop.Finish();  // re-raises SIGINT/SIGTERM: exit 130/143 (core/signal_cleanup.h)
    return;
  }
  if (run.outcome != navigation::LiveOutcome::kArrived) {
    ctx.logger.Error("the robot did not reach the route's last node (" +
                     std::string(navigation::LiveOutcomeName(run.outcome)) +
                     (run.reason.empty() ? "" : ": " + run.reason) + ")");
    ctx.exit_code = static_cast<int>(ExitCode::kRuntimeError);
  }
}

}  // namespace evermap::app
