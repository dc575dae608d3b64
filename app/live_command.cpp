// `evermap live --ini live.ini --map office.evmap [--mode localise|update]`:
// the sensors of a rawlog-grabber INI run through MRPT's drivers
// (io/live_source.h) and are recorded as rawlog-grabber records them; every
// panorama is localised as it arrives with the localiser of `evermap
// localise` (map/localiser.h). One line per panorama on stdout and, with
// --json-lines, one JSON object per line (stamp, best_node, similarity,
// yaw_deg, lag_ms = wall time of the result minus the panorama's arrival).
// --mode update also applies the daily memory update at each day boundary
// and at the end, saving the map each time (live_update.h).
// Exit 0 once every sensor has ended; SIGINT/SIGTERM stop the sensors, close
// the recording, apply the update (update mode) and then end the process as
// core/signal_cleanup.h says (130/143). Wiring only.
#include "live_command.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <mrpt/obs/CObservationImage.h>
#include <nlohmann/json.hpp>
#include <string>

#include "evermap/core/error.h"
#include "evermap/core/text.h"
#include "evermap/core/time.h"
#include "evermap/io/live_config.h"
#include "evermap/io/live_source.h"
#include "evermap/io/live_stop_signal.h"
#include "evermap/map/localiser.h"
#include "evermap/map/map_bundle.h"
#include "evermap/vision/angles.h"
#include "evermap/vision/observation_view.h"
#include "live_update.h"
#include "map_input.h"

namespace evermap::app {
namespace {

struct LiveArgs {
  std::string ini;
  std::string map;
  std::string mode = "localise";
  std::string map_ini;
  std::string views;  // empty: [map_localise] mode
  std::string json_lines;
  std::string record;
  std::string label = "PANO";
  std::string odometry = "auto";
  bool wait = false;  // update mode: wait for another writer of the bundle
};

int64_t SteadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void OnEvent(const io::LiveEvent& e, AppContext& ctx) {
  if (e.kind == io::LiveEvent::Kind::kEnded || e.kind == io::LiveEvent::Kind::kStalled) {
    ctx.logger.Warn(e.text);
  } else {
    ctx.logger.Info(e.text);
  }
}

void RunLive(const LiveArgs& a, AppContext& ctx) {
  const MapConfig config = LoadMapConfig(a.map_ini);
  std::ofstream json_out;
  std::optional<LiveUpdate> update;  // update mode: holds the bundle's lock until the end
  std::optional<map::HybridMap> loaded;
  if (a.mode == "update") {
    const LiveUpdate::Output output{&std::cout, a.json_lines.empty() ? nullptr : &json_out};
    update.emplace(a.map, a.map_ini, config, a.wait, output, ctx);
  } else {
    loaded = map::LoadBundle(a.map);
  }
  const map::HybridMap& hybrid = update ? update->map() : *loaded;
  const vision::EquirectCamera camera = update ? update->camera() : MapCamera(hybrid, a.map);
  map::ViewMode views = config.pipeline.localise.mode;
  if (!a.views.empty()) views = *map::ParseViewMode(a.views);
  // The adaptive views change with every update: update mode localises
  // against them through LiveUpdate; static views never change.
  std::optional<map::Localiser> localiser;
  if (!update || views == map::ViewMode::kStatic) {
    localiser.emplace(hybrid, views, config.pipeline.localise, config.pipeline.matching, config.pipeline.pose);
  }
  vision::FeatureExtractor extractor(config.features);

  if (!a.json_lines.empty()) {
    json_out.open(a.json_lines, std::ios::out | std::ios::trunc);
    if (!json_out) throw IoError(ErrnoMessage("--json-lines " + a.json_lines + ": cannot create", errno));
  }

  io::LiveStopSignal stop;
  io::LiveSourceOptions options;
  options.record_dir = a.record;
  options.stop_requested = [] { return io::LiveStopSignal::received() != 0; };
  options.report = [&ctx](const io::LiveEvent& e) { OnEvent(e, ctx); };
  io::LiveSource source(io::LiveConfig::Load(a.ini), options);
  source.set_odometry_policy(*io::ParseOdometryPolicy(a.odometry));
  std::cout << "recording " << source.recording().rawlog << "\n" << std::flush;

  uint64_t panoramas = 0;
  uint64_t localised = 0;
  double lag_sum_ms = 0;
  double lag_max_ms = 0;
  const io::SourceStats delivered = source.Run([&](const io::SourceItem& item) {
    const auto* image = dynamic_cast<const mrpt::obs::CObservationImage*>(item.observation);
    if (image == nullptr || image->sensorLabel != a.label) return;
    vision::SphericalView view = vision::ViewFromObservation(*image, camera, extractor);
    map::LocaliseResult r;
    if (localiser) r = localiser->Localise(view);
    if (update) {
      map::Keyframe k{image->timestamp.time_since_epoch().count(), item.odometry.value_or(Pose2D{}),
                      std::move(view)};
      map::LocaliseResult adaptive = update->Add(std::move(k));
      if (!localiser) r = std::move(adaptive);
    }
    const double lag_ms = static_cast<double>(SteadyNowNs() - source.current_arrival_ns()) * 1e-6;
    ++panoramas;
    if (r.best) ++localised;
    lag_sum_ms += lag_ms;
    lag_max_ms = std::max(lag_max_ms, lag_ms);
    const std::string stamp = FormatIsoUtc(image->timestamp.time_since_epoch().count());
    std::cout << stamp << "  node " << (r.best ? std::to_string(*r.best) : std::string("-")) << "  similarity "
              << r.similarity << "  yaw_deg "
              << (r.yaw_rad ? FormatFixed(vision::RadToDeg(*r.yaw_rad), 1) : std::string("-")) << "  lag_ms "
              << FormatFixed(lag_ms, 0) << std::endl;
    if (json_out.is_open()) {
      nlohmann::json j;
      j["stamp"] = stamp;
      j["entry"] = item.entry;
      j["label"] = image->sensorLabel;
      j["best_node"] = r.best ? nlohmann::json(*r.best) : nlohmann::json();
      j["similarity"] = r.similarity;
      j["runner_up"] = r.runner_up ? nlohmann::json(*r.runner_up) : nlohmann::json();
      j["runner_up_similarity"] = r.runner_up_similarity;
      j["yaw_deg"] = r.yaw_rad ? nlohmann::json(vision::RadToDeg(*r.yaw_rad)) : nlohmann::json();
      j["lag_ms"] = lag_ms;
      json_out << j.dump() << std::endl;
    }
  });

  const io::LiveRunStats run = source.stats();
  for (const io::LiveSensorStatus& s : source.Sensors()) {
    std::cout << "sensor [" << s.section << "] " << s.driver << " (" << s.label << "): " << s.observations
              << " observations; " << (s.end_reason.empty() ? std::string("not started") : s.end_reason) << "\n";
  }
  std::cout << localised << " / " << panoramas << " panoramas localised (" << map::ViewModeName(views)
            << " views, " << hybrid.nodes.size() << " nodes); " << delivered.items << " observations delivered";
  if (panoramas > 0) {
    std::cout << "; lag mean " << FormatFixed(lag_sum_ms / static_cast<double>(panoramas), 0) << " ms, max "
              << FormatFixed(lag_max_ms, 0) << " ms";
  }
  std::cout << "\nrecorded " << run.recorded << " observations to " << source.recording().rawlog;
  if (run.late > 0) std::cout << " (" << run.late << " arrived after the reorder window, out of order)";
  if (run.undelivered > 0) std::cout << "; " << run.undelivered << " recorded but not localised (stopped)";
  std::cout << "\n" << std::flush;
  if (update) {
    update->Finish();  // also after a stop: the day so far is applied and saved
    std::cout << update->Summary() << "\n" << std::flush;
  }
  if (json_out.is_open()) {
    json_out.close();
    if (!json_out) throw IoError("--json-lines " + a.json_lines + ": write failed");
  }
  if (run.stopped) {
    stop.Finish();  // re-raises SIGINT/SIGTERM: exit 130/143 (core/signal_cleanup.h)
    return;
  }
  if (run.recorded == 0) {
    std::string why;
    for (const io::LiveSensorStatus& s : source.Sensors()) why += "; [" + s.section + "]: " + s.end_reason;
    throw DataError(source.Name() + ": no sensor delivered any observation (nothing recorded)" + why);
  }
}

}  // namespace

void AddLiveCommands(CLI::App& root, AppContext& ctx) {
  auto args = std::make_shared<LiveArgs>();
  auto* cmd = root.add_subcommand(
      "live", "Run the sensors of a rawlog-grabber INI through MRPT's drivers, record them and localise "
              "every panorama as it arrives");
  ctx.Reads(cmd->add_option("--ini", args->ini, "rawlog-grabber INI: [global] and one section per sensor")
                ->required()
                ->type_name("FILE"));
  ctx.Reads(cmd->add_option("--map", args->map, "Map bundle directory (*.evmap)")->required()->type_name("DIR"));
  cmd->add_option("--mode", args->mode,
                  "What to do with the stream: localise | update (also apply the daily memory update at each "
                  "[map_update] day_boundary_h on the panoramas' stamps and at the end, saving the map)")
      ->check(CLI::IsMember({"localise", "update"}))
      ->capture_default_str();
  ctx.Reads(cmd->add_option("--map-ini", args->map_ini, "map pipeline and vision sections, e.g. ini/map.ini")
                ->type_name("FILE"));
  cmd->add_option("--views", args->views,
                  "Reference views: static (teach) | adaptive (LTM); default [map_localise] mode")
      ->check(CLI::IsMember({"static", "adaptive"}));
  ctx.Writes(cmd->add_option("--json-lines", args->json_lines,
                             "Also write one JSON object per panorama (and, with --mode update, one per "
                             "applied update, \"event\": \"update\") and line")
                 ->type_name("FILE"));
  ctx.Writes(cmd->add_option("--record", args->record,
                             "Directory of the recording (default: where [global] rawlog_prefix says)")
                 ->type_name("DIR"));
  cmd->add_option("--label", args->label, "Sensor label of the panoramas")->capture_default_str();
  cmd->add_option("--odometry", args->odometry, "Odometry policy: auto | observations | actions")
      ->check(CLI::IsMember({"auto", "observations", "actions"}))
      ->capture_default_str();
  cmd->add_flag("--wait", args->wait,
                "With --mode update: if another evermap command is updating the map, wait for it instead of "
                "failing");
  cmd->callback([args, &ctx] { RunLive(*args, ctx); });
}

}  // namespace evermap::app
