// `evermap localise`: the node of every panorama of a rawlog, against the
// static (teach) or adaptive (LTM) reference views of a map
// (modules/map/localiser.h). The panoramas come from --rawlog FILE or
// --live INI (source_arg.h: a signal ends a live input, then every panorama
// received is localised and reported). Wiring only.
#include <cstdio>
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
#include "evermap/map/localiser.h"
#include "evermap/map/map_bundle.h"
#include "evermap/vision/angles.h"
#include "map_input.h"
#include "source_arg.h"

namespace evermap::app {
namespace {

struct LocaliseArgs {
  std::string map;
  SourceInput input;
  std::string ini;
  std::string mode;  // empty: [map_localise] mode
  std::string csv;
  std::string label = "PANO";
  bool json = false;
};

void RunLocalise(const LocaliseArgs& a, AppContext& ctx) {
  const MapConfig config = LoadMapConfig(a.ini);
  const map::HybridMap hybrid = map::LoadBundle(a.map);
  const vision::EquirectCamera camera = MapCamera(hybrid, a.map);
  map::ViewMode mode = config.pipeline.localise.mode;
  if (!a.mode.empty()) mode = *map::ParseViewMode(a.mode);
  InputSource source = OpenSource(a.input, ctx);
  const map::KeyframeRead read = ReadKeyframes(source.get(), a.label, camera, config.features, false, ctx);
  source.EndOfInput(ctx);
  const map::Localiser localiser(hybrid, mode, config.pipeline.localise, config.pipeline.matching,
                                 config.pipeline.pose);

  nlohmann::json rows = nlohmann::json::array();
  std::string csv = "time,best_node,similarity,runner_up,runner_up_similarity,yaw_deg\n";
  size_t localised = 0;
  ProgressLine progress("localising", read.keyframes.size(), ctx.ShowProgress(), " panoramas");
  for (size_t i = 0; i < read.keyframes.size(); ++i) {
    const map::Keyframe& k = read.keyframes[i];
    const map::LocaliseResult r = localiser.Localise(k.view);
    progress.Update(i + 1);
    if (r.best) ++localised;
    nlohmann::json row;
    row["time"] = FormatIsoUtc(k.stamp);
    row["best_node"] = r.best ? nlohmann::json(*r.best) : nlohmann::json();
    row["similarity"] = r.similarity;
    row["runner_up"] = r.runner_up ? nlohmann::json(*r.runner_up) : nlohmann::json();
    row["runner_up_similarity"] = r.runner_up_similarity;
    row["yaw_deg"] = r.yaw_rad ? nlohmann::json(vision::RadToDeg(*r.yaw_rad)) : nlohmann::json();
    csv += row["time"].get<std::string>() + "," + (r.best ? std::to_string(*r.best) : "") + "," +
           std::to_string(r.similarity) + "," + (r.runner_up ? std::to_string(*r.runner_up) : "") +
           "," + std::to_string(r.runner_up_similarity) + "," +
           (r.yaw_rad ? FormatFixed(vision::RadToDeg(*r.yaw_rad), 2) : "") + "\n";
    rows.push_back(row);
  }
  progress.Finish();
  if (!a.csv.empty()) WriteFileAtomically(a.csv, csv);

  if (a.json) {
    nlohmann::json j;
    j["map"] = a.map;
    j["rawlog"] = source.rawlog_path();
    if (source.live()) j["live"] = a.input.live;
    j["mode"] = map::ViewModeName(mode);
    j["panoramas"] = read.keyframes.size();
    j["localised"] = localised;
    j["results"] = rows;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "time                      node  similarity  runner-up  similarity  yaw_deg\n";
  for (const auto& row : rows) {
    std::cout << row["time"].get<std::string>() << "  "
              << (row["best_node"].is_null() ? std::string("   -")
                                             : FormatFixed(row["best_node"].get<int>(), 0))
              << "  " << row["similarity"].get<int>() << "  "
              << (row["runner_up"].is_null() ? std::string("-")
                                             : FormatFixed(row["runner_up"].get<int>(), 0))
              << "  " << row["runner_up_similarity"].get<int>() << "  "
              << (row["yaw_deg"].is_null() ? std::string("-")
                                           : FormatFixed(row["yaw_deg"].get<double>(), 1))
              << "\n";
  }
  std::cout << localised << " / " << read.keyframes.size() << " panoramas localised ("
            << map::ViewModeName(mode) << " views, " << hybrid.nodes.size() << " nodes)";
  if (!a.csv.empty()) std::cout << "; CSV: " << a.csv;
  std::cout << "\n";
}

}  // namespace

void AddLocaliseCommands(CLI::App& root, AppContext& ctx) {
  auto args = std::make_shared<LocaliseArgs>();
  auto* cmd = root.add_subcommand("localise", "Localise every panorama of a rawlog in a map");
  ctx.Reads(cmd->add_option("--map", args->map, "Map bundle directory (*.evmap)")
                ->required()
                ->type_name("DIR"));
  AddSourceInput(*cmd, args->input, "Rawlog with the query panoramas", ctx);
  ctx.Reads(AddIniOption(*cmd, args->ini, "map pipeline and vision sections, e.g. ini/map.ini"));
  cmd->add_option("--mode", args->mode,
                  "Reference views: static (teach) | adaptive (LTM); default [map_localise] mode")
      ->check(CLI::IsMember({"static", "adaptive"}));
  ctx.Writes(cmd->add_option("--csv", args->csv, "Also write the results as CSV")->type_name("FILE"));
  cmd->add_option("--label", args->label, "Sensor label of the panoramas")->capture_default_str();
  AddJsonFlag(*cmd, args->json);
  cmd->callback([args, &ctx] { RunLocalise(*args, ctx); });
}

}  // namespace evermap::app
