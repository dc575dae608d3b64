// `evermap places build | predict | localise | info`: spectral image feature
// places (Krajník et al. §IV-B), the image modality beside `evermap
// temporal`'s occupancy octrees. build and localise read --rawlog FILE or
// --live INI (source_arg.h). Wiring only.
#include "places_command.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <iostream>
#include <memory>
#include <numbers>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/core/progress.h"
#include "evermap/core/text.h"
#include "evermap/core/time.h"
#include "evermap/eval/feature_localisation.h"
#include "evermap/export/feature_place_drawing.h"
#include "evermap/export/image_file.h"
#include "evermap/temporal/feature_place_file.h"
#include "evermap/temporal/frame.h"
#include "evermap/temporal/place_feature_frames.h"
#include "evermap/temporal/temporal_map.h"
#include "localisation_output.h"
#include "orders_arg.h"
#include "pipeline_configs.h"
#include "source_arg.h"

namespace evermap::app {
namespace {

using namespace evermap::temporal;

std::string PlaceList(const FeaturePlaceMap& map) {
  std::string names;
  for (const FeaturePlace& p : map.places()) names += (names.empty() ? "" : ", ") + p.name();
  return names;
}

std::string FormatBytes(size_t bytes) {
  if (bytes >= 10 * 1024 * 1024) return FormatFixed(static_cast<double>(bytes) / (1024.0 * 1024.0), 1) + " MiB";
  if (bytes >= 10 * 1024) return FormatFixed(static_cast<double>(bytes) / 1024.0, 1) + " KiB";
  return std::to_string(bytes) + " B";
}

void PrintPlace(const FeaturePlace& p, const PlaceImage* image) {
  const FeaturePlaceMemory m = p.Memory();
  std::cout << "  " << p.name() << ": " << p.observation_count() << " observations, " << p.feature_count()
            << " features; memory " << FormatBytes(m.total()) << " (timelines " << FormatBytes(m.timeline_bytes)
            << ", features " << FormatBytes(m.feature_bytes) << ", models " << FormatBytes(m.model_bytes) << ")\n";
  if (p.observation_count() > 0) {
    std::cout << "    observed " << FormatIsoUtc(p.observation_times().front()) << " .. "
              << FormatIsoUtc(p.observation_times().back()) << ", place pose (" << p.def().pose.x << ", "
              << p.def().pose.y << ", " << FormatFixed(p.def().pose.yaw * 180 / std::numbers::pi, 1) << " deg)";
    if (image != nullptr) {
      std::cout << ", last image " << image->camera.width << " x " << image->camera.height << " at "
                << FormatIsoUtc(image->stamp);
    }
    std::cout << "\n";
  }
}

// ---- build -----------------------------------------------------------------
struct BuildArgs {
  SourceInput input;
  std::string places, ini, output;
};

void RunBuild(const BuildArgs& a, AppContext& ctx) {
  const PlacesConfig cfg = LoadPlacesConfig(a.ini);
  const config::IniFile places_ini = config::IniFile::Load(a.places);
  FeaturePlaceBuilder builder(LoadPlaces(places_ini), cfg.places, cfg.frames);
  ProgressLine progress("places build", 0, ctx.ShowProgress(), "frames");
  uint64_t frames = 0, used = 0, verified = 0, merged = 0, joined = 0;
  InputSource source = OpenSource(a.input, ctx);
  ReadImageFrames(source.get(), cfg.frames, [&](const ImageFrame& f) {
    const ImageFrameOutcome out = builder.Add(f);
    ++frames;
    if (out.place >= 0) {
      ++used;
      verified += out.summary.verified;
      merged += out.summary.merged;
      joined += out.summary.joined;
    }
    progress.Update(frames);
  });
  progress.Finish();
  source.EndOfInput(ctx);
  if (used == 0) {
    throw DataError(source.Name() + ": no image frame with odometry within place_radius_m of a place in " + a.places);
  }
  const FeaturePlaceFile file = builder.Finish();
  SaveFeaturePlaceFile(file.map, file.images, a.output);
  std::cout << "built " << a.output << " from " << used << " of " << frames << " image frames, "
            << file.map.size() << " places, orders 0.." << file.map.config().model.max_order << " ("
            << verified << " verified and " << merged << " merged re-observations, " << joined
            << " features joined)\n";
  for (const FeaturePlace& p : file.map.places()) PrintPlace(p, file.ImageOf(p.name()));
}

// ---- predict ---------------------------------------------------------------
struct PredictArgs {
  std::string map, place, at, png, ini;
  int order = -1;
};

void RunPredict(const PredictArgs& a) {
  FeaturePlaceFile file = LoadFeaturePlaceFile(a.map);
  if (!a.ini.empty()) file.map.SetRuntimeOptions(LoadPlacesConfig(a.ini).places);
  const FeaturePlace* place = file.map.Find(a.place);
  if (place == nullptr) {
    throw UsageError("--place \"" + ShownText(a.place) + "\": not in " + a.map + " (places: " + PlaceList(file.map) + ")");
  }
  const int max_order = file.map.config().model.max_order;
  const int order = a.order < 0 ? max_order : a.order;
  if (order > max_order) {
    throw UsageError("--order " + std::to_string(order) + ": the map keeps at most " + std::to_string(max_order) +
                     " components");
  }
  if (!place->fitted()) throw DataError(a.map + ": place \"" + a.place + "\" has no fitted models");
  const Ticks t = ParseIsoUtc(a.at);
  const double t_s = ToUnixSeconds(t);
  const std::vector<float> p = place->Predict(t_s, order);
  const std::vector<uint32_t> set = place->PredictedSet(t_s, order, file.map.config().prediction);
  const FeaturePredictionOptions& rule = file.map.config().prediction;
  std::cout << a.place << " at " << FormatIsoUtc(t) << " (order " << order << "): " << set.size() << " of "
            << p.size() << " features predicted ("
            << (rule.rule == PredictionRule::kThreshold ? "p >= " + FormatFixed(rule.threshold, 2)
                                                        : "the " + std::to_string(rule.top_k) + " most probable")
            << ")\n";
  if (a.png.empty()) return;
  const PlaceImage* image = file.ImageOf(a.place);
  if (image == nullptr) throw DataError(a.map + ": place \"" + a.place + "\" has no stored image to draw on");
  exporting::PredictedFeatureCounts counts;
  const cv::Mat png = exporting::DrawPredictedFeatures(
      *image, *place, p, set, a.place + " at " + FormatIsoUtc(t) + ", order " + std::to_string(order), &counts);
  exporting::WritePng(a.png, png);
  std::cout << "wrote " << a.png << " (" << counts.predicted_drawn << " predicted and " << counts.other_drawn
            << " other features drawn on the image of " << FormatIsoUtc(image->stamp) << ")\n";
}

// ---- localise --------------------------------------------------------------
struct LocaliseArgs {
  std::string map;
  SourceInput input;
  std::string ini, orders = "0..4", csv;
};

void RunLocalise(const LocaliseArgs& a, AppContext& ctx) {
  const PlacesConfig cfg = LoadPlacesConfig(a.ini);
  FeaturePlaceMap map = LoadFeaturePlaceMap(a.map);
  if (!a.ini.empty()) map.SetRuntimeOptions(cfg.places);
  if (!map.fitted()) throw DataError(a.map + ": the places are not fitted");
  eval::FeatureLocalisationRequest request;
  request.orders = ParseOrders("--order", a.orders, map.config().model.max_order, "the map's max_order");
  request.frames = cfg.frames;
  std::string csv = eval::LocalisationCsvHeader(eval::PlaceNames(map));
  ProgressLine progress("places localise", 0, ctx.ShowProgress(), "frames");
  InputSource source = OpenSource(a.input, ctx);
  uint64_t scored = 0;
  const eval::TemporalLocalisationReport report =
      eval::EvaluateFeatureLocalisation(source.get(), map, request, [&](const eval::LocalisationTrial& t) {
        if (t.order_index == 0) progress.Update(++scored);
        csv += eval::LocalisationCsvRow(t);
        if (ctx.verbose == 0 && ctx.quiet) return;
        std::cout << TrialLine(t, 0) << "\n";
      });
  progress.Finish();
  source.EndOfInput(ctx);
  if (report.frames == 0) throw DataError(source.Name() + ": no image frames");
  PrintErrorRates(report);
  if (!a.csv.empty()) {
    WriteFileAtomically(a.csv, csv);
    std::cout << "wrote " << a.csv << "\n";
  }
}

// ---- info ------------------------------------------------------------------
struct InfoArgs {
  std::string map;
  bool json = false;
};

void RunInfo(const InfoArgs& a) {
  const FeaturePlaceFile file = LoadFeaturePlaceFile(a.map);
  const FeaturePlaceOptions& o = file.map.config().model;
  if (a.json) {
    nlohmann::ordered_json j;
    j["file"] = a.map;
    j["kind"] = "spectral feature places";
    j["max_order"] = o.max_order;
    j["base_period_s"] = o.base_period_s;
    j["harmonics"] = o.harmonics;
    j["max_features"] = o.max_features;
    j["places"] = nlohmann::ordered_json::array();
    for (const FeaturePlace& p : file.map.places()) {
      const FeaturePlaceMemory m = p.Memory();
      nlohmann::ordered_json e;
      e["name"] = p.name();
      e["pose"] = {p.def().pose.x, p.def().pose.y, p.def().pose.yaw * 180 / std::numbers::pi};
      e["observations"] = p.observation_count();
      e["features"] = p.feature_count();
      e["fitted"] = p.fitted();
      e["first"] = p.observation_count() > 0 ? FormatIsoUtc(p.observation_times().front()) : "";
      e["last"] = p.observation_count() > 0 ? FormatIsoUtc(p.observation_times().back()) : "";
      e["memory_bytes"] = {{"timelines", m.timeline_bytes},
                           {"features", m.feature_bytes},
                           {"models", m.model_bytes},
                           {"total", m.total()}};
      const PlaceImage* image = file.ImageOf(p.name());
      e["image"] = image == nullptr ? nlohmann::ordered_json(nullptr)
                                    : nlohmann::ordered_json{{"width", image->camera.width},
                                                             {"height", image->camera.height},
                                                             {"stamp", FormatIsoUtc(image->stamp)}};
      j["places"].push_back(e);
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << a.map << ": spectral feature places, " << file.map.size() << " places, max order " << o.max_order
            << ", candidates T = " << o.base_period_s << " s / 1.." << o.harmonics << ", at most " << o.max_features
            << " features per place\n";
  for (const FeaturePlace& p : file.map.places()) PrintPlace(p, file.ImageOf(p.name()));
}

}  // namespace

void AddPlacesCommands(CLI::App& root, AppContext& ctx) {
  auto* group =
      root.add_subcommand("places", "Spectral image feature places: build, predict, localise (Krajnik et al. IV-B)");
  group->require_subcommand(1);

  auto build_args = std::make_shared<BuildArgs>();
  auto* build = group->add_subcommand("build", "Build spectral feature places (.evpl) from a rawlog");
  AddSourceInput(*build, build_args->input, "Input rawlog (RGB-D frames with an RGB image, odometry)", ctx);
  ctx.Reads(build->add_option("--places", build_args->places, "Places INI (one section per place: x_m, y_m, yaw_deg)")
                ->required()
                ->type_name("FILE"));
  ctx.Reads(AddIniOption(*build, build_args->ini, "[places_*] sections, e.g. ini/places_features.ini"));
  ctx.Writes(AddOutputOption(*build, build_args->output, "Output feature places (.evpl)", true));
  build->callback([build_args, &ctx] { RunBuild(*build_args, ctx); });

  auto predict_args = std::make_shared<PredictArgs>();
  auto* predict = group->add_subcommand("predict", "The features a place is predicted to show at a time");
  ctx.Reads(predict->add_option("--map", predict_args->map, "Feature places (.evpl)")->required()->type_name("FILE"));
  predict->add_option("--place", predict_args->place, "Place name")->required();
  predict->add_option("--at", predict_args->at, "Time, UTC (e.g. 2026-11-10T12:30)")->required()->type_name("TIME");
  predict->add_option("--order", predict_args->order, "Spectral order (default: the map's max_order)");
  ctx.Reads(AddIniOption(*predict, predict_args->ini, "[places_prediction] (the predicted-set rule)"));
  ctx.Writes(predict->add_option("--png", predict_args->png, "PNG: the predicted features on the place's last image")
                 ->type_name("FILE"));
  predict->callback([predict_args] { RunPredict(*predict_args); });

  auto loc_args = std::make_shared<LocaliseArgs>();
  auto* loc = group->add_subcommand("localise", "Recognise the place of every image by predicted features");
  ctx.Reads(loc->add_option("--map", loc_args->map, "Feature places (.evpl)")->required()->type_name("FILE"));
  AddSourceInput(*loc, loc_args->input, "Rawlog to localise", ctx);
  loc->add_option("--order", loc_args->orders, "Orders to compare: 0..4, 2 or 0,2,4")->capture_default_str();
  ctx.Reads(AddIniOption(*loc, loc_args->ini, "[places_*] run-time sections, e.g. ini/places_features.ini"));
  ctx.Writes(loc->add_option("--csv", loc_args->csv, "Write per-frame results as CSV")->type_name("FILE"));
  loc->callback([loc_args, &ctx] { RunLocalise(*loc_args, ctx); });

  auto info_args = std::make_shared<InfoArgs>();
  auto* info = group->add_subcommand("info", "Describe feature places (.evpl)");
  ctx.Reads(info->add_option("--map", info_args->map, "Feature places (.evpl)")->required()->type_name("FILE"));
  AddJsonFlag(*info, info_args->json);
  info->callback([info_args] { RunInfo(*info_args); });
}

}  // namespace evermap::app
