// `evermap temporal build | predict | localise | info`: spectral occupancy
// octrees of the places of a site (modules/temporal). build and localise read
// --rawlog FILE or --live INI (source_arg.h: a signal ends a live input and
// the command finishes with what it received).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>

#include "app_context.h"
#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/core/options_file.h"
#include "evermap/core/progress.h"
#include "evermap/core/text.h"
#include "evermap/eval/temporal_localisation.h"
#include "evermap/export/temporal_export.h"
#include "evermap/temporal/localisation.h"
#include "evermap/temporal/map_builder.h"
#include "evermap/temporal/place_measures.h"
#include "evermap/temporal/range_frames.h"
#include "localisation_output.h"
#include "orders_arg.h"
#include "pipeline_configs.h"
#include "source_arg.h"

namespace evermap::app {
namespace {

using namespace evermap::temporal;

void PrintMemory(const PlaceMap& p) {
  const MemoryReport m = Measure(p);
  std::cout << "  " << p.name() << ": " << m.cells << " cells (" << m.dynamic_cells << " dynamic), "
            << p.stats().frames << " frames (" << p.stats().registered << " ICP-registered), "
            << p.stats().samples << " cell samples\n"
            << "    memory: octree " << FormatFixed(m.node_bytes_per_cell, 1) << " B/cell, spectral "
            << FormatFixed(m.spectral_bytes_per_cell, 2) << " B/cell + " << m.fixed_bytes
            << " B candidate table (static cell " << FormatFixed(m.static_cell_bytes, 0)
            << " B beyond the node); raw occupancy bits " << m.raw_bits / 8 << " B, compression "
            << FormatFixed(m.compression_ratio, 1) << ":1\n";
}

// ---- build -----------------------------------------------------------------
struct BuildArgs {
  SourceInput input;
  std::string places, ini, output, sensor;
};

void RunBuild(const BuildArgs& a, AppContext& ctx) {
  const TemporalConfig cfg = LoadTemporalConfig(a.ini);
  const config::IniFile places_ini = config::IniFile::Load(a.places);
  TemporalMapBuilder builder(LoadPlaces(places_ini), cfg.octree, cfg.registration);
  ProgressLine progress("temporal build", 0, ctx.ShowProgress(), "frames");
  uint64_t frames = 0, used = 0, registered = 0;
  RangeFrameOptions ro;
  ro.range_image_decimation = cfg.octree.range_image_decimation;
  InputSource source = OpenSource(a.input, ctx);
  ReadRangeFrames(source.get(), ro, [&](const RangeFrame& f) {
    if (!a.sensor.empty() && f.sensor_label != a.sensor) return;
    const FrameOutcome out = builder.Add(f);
    ++frames;
    if (out.place >= 0) ++used;
    if (out.registered) ++registered;
    progress.Update(frames);
  });
  progress.Finish();
  source.EndOfInput(ctx);
  if (used == 0) {
    throw DataError(source.Name() + ": no range frame with odometry within place_radius_m of a place in " + a.places);
  }
  const TemporalMap map = builder.Finish();
  SaveTemporalMap(map, a.output);
  std::cout << "built " << a.output << " from " << used << " of " << frames << " range frames ("
            << registered << " ICP-registered), resolution " << map.octree.resolution_m << " m\n";
  for (const PlaceMap& p : map.places) PrintMemory(p);
}

// ---- predict ---------------------------------------------------------------
struct PredictArgs {
  std::string map, place, at, output, png, scene, dynamics;
  double slice_z_m = 1.0;
  int order = -1;
};

void RunPredict(const PredictArgs& a) {
  if (a.output.empty() && a.png.empty() && a.scene.empty() && a.dynamics.empty()) {
    throw UsageError("nothing to write: give -o FILE.bt, --png, --3dscene and/or --dynamics");
  }
  const TemporalMap map = LoadTemporalMap(a.map);
  const PlaceMap* place = map.Find(a.place);
  if (place == nullptr) {
    std::string names;
    for (const PlaceMap& p : map.places) names += (names.empty() ? "" : ", ") + p.name();
    throw UsageError("--place \"" + ShownText(a.place) + "\": not in " + a.map + " (places: " + names + ")");
  }
  const int order = a.order < 0 ? map.octree.max_order : a.order;
  if (order > map.octree.max_order) {
    throw UsageError("--order " + std::to_string(order) + ": the map keeps at most " +
                     std::to_string(map.octree.max_order) + " components");
  }
  const Ticks t = ParseIsoUtc(a.at);
  const std::vector<float> p = place->PredictAll(ToUnixSeconds(t), order);
  const CellCounts counts = CountCells(p);
  std::cout << a.place << " at " << FormatIsoUtc(t) << " (order " << order << "): " << counts.occupied
            << " occupied, " << counts.free << " free of " << p.size() << " cells\n";
  if (!a.output.empty()) {
    exporting::WriteOctomapBt(*place, p, a.output);
    std::cout << "wrote " << a.output << "\n";
  }
  if (!a.png.empty()) {
    exporting::WriteSlicePng(*place, p, a.slice_z_m, a.png);
    std::cout << "wrote " << a.png << " (slice at z = " << a.slice_z_m << " m)\n";
  }
  if (!a.scene.empty()) {
    exporting::WritePlaceScene(*place, p, a.scene);
    std::cout << "wrote " << a.scene << "\n";
  }
  if (!a.dynamics.empty()) {
    exporting::WriteDynamicsPng(*place, a.dynamics);
    std::cout << "wrote " << a.dynamics << "\n";
  }
}

// ---- localise --------------------------------------------------------------
struct LocaliseArgs {
  std::string map;
  SourceInput input;
  std::string ini, orders = "0..4", csv, sensor;
};

void RunLocalise(const LocaliseArgs& a, AppContext& ctx) {
  const TemporalConfig cfg = LoadTemporalConfig(a.ini);
  const TemporalMap map = LoadTemporalMap(a.map);
  const std::vector<int> orders = ParseOrders("--order", a.orders, map.octree.max_order, "the map's max_order");
  const Localiser localiser(map, cfg.registration, cfg.localisation);
  std::string csv = eval::LocalisationCsvHeader(map);
  ProgressLine progress("temporal localise", 0, ctx.ShowProgress(), "frames");
  eval::TemporalLocalisationRequest request;
  request.orders = orders;
  request.sensor = a.sensor;
  request.frames.range_image_decimation = map.octree.range_image_decimation;
  InputSource source = OpenSource(a.input, ctx);
  uint64_t scored = 0;
  const eval::TemporalLocalisationReport report =
      eval::EvaluateTemporalLocalisation(source.get(), map, localiser, request, [&](const eval::LocalisationTrial& t) {
        if (t.order_index == 0) progress.Update(++scored);
        csv += eval::LocalisationCsvRow(t);
        if (ctx.verbose == 0 && ctx.quiet) return;
        std::cout << TrialLine(t, 3) << "\n";
      });
  progress.Finish();
  source.EndOfInput(ctx);
  if (report.frames == 0) throw DataError(source.Name() + ": no range frames");
  PrintErrorRates(report);
  if (!a.csv.empty()) {
    WriteFileAtomically(a.csv, csv);
    std::cout << "wrote " << a.csv << "\n";
  }
}

// ---- info ------------------------------------------------------------------
void RunInfo(const std::string& path) {
  const TemporalMap map = LoadTemporalMap(path);
  const OctreeOptions& o = map.octree;
  std::cout << path << ": temporal map, " << map.places.size() << " places, resolution " << o.resolution_m
            << " m, max range " << o.max_range_m << " m, max order " << o.max_order << ", candidates T = "
            << o.base_period_s << " s / 1.." << o.harmonics << "\n";
  for (const PlaceMap& p : map.places) {
    PrintMemory(p);
    if (p.stats().frames > 0) {
      std::cout << "    observed " << FormatIsoUtc(p.stats().first) << " .. " << FormatIsoUtc(p.stats().last)
                << ", place pose (" << p.def().pose.x << ", " << p.def().pose.y << ", "
                << FormatFixed(p.def().pose.yaw * 180 / 3.141592653589793, 1) << " deg)\n";
    }
  }
}

}  // namespace

void AddTemporalCommands(CLI::App& root, AppContext& ctx) {
  auto* group = root.add_subcommand("temporal", "Spectral occupancy octrees per place: build, predict, localise");
  group->require_subcommand(1);

  auto build_args = std::make_shared<BuildArgs>();
  auto* build = group->add_subcommand("build", "Build a temporal map (.evtm) from a rawlog");
  AddSourceInput(*build, build_args->input, "Input rawlog (RGB-D or 2D scans with odometry)", ctx);
  ctx.Reads(build->add_option("--places", build_args->places, "Places INI (one section per place: x_m, y_m, yaw_deg)")
      ->required()->type_name("FILE"));
  ctx.Reads(AddIniOption(*build, build_args->ini, "[temporal_octree] / [temporal_registration], e.g. ini/temporal.ini"));
  build->add_option("--sensor", build_args->sensor, "Use only frames of this sensor label");
  ctx.Writes(AddOutputOption(*build, build_args->output, "Output map (.evtm)", true));
  build->callback([build_args, &ctx] { RunBuild(*build_args, ctx); });

  auto predict_args = std::make_shared<PredictArgs>();
  auto* predict = group->add_subcommand("predict", "Predict a place's map at a time and export it");
  ctx.Reads(predict->add_option("--map", predict_args->map, "Temporal map (.evtm)")->required()->type_name("FILE"));
  predict->add_option("--place", predict_args->place, "Place name")->required();
  predict->add_option("--at", predict_args->at, "Time, UTC (e.g. 2026-11-10T12:30)")->required()->type_name("TIME");
  predict->add_option("--order", predict_args->order, "Spectral order (default: the map's max_order)");
  ctx.Writes(AddOutputOption(*predict, predict_args->output, "OctoMap binary tree (.bt, octovis)", false));
  ctx.Writes(predict->add_option("--png", predict_args->png, "PNG slice of the predicted map")->type_name("FILE"));
  predict->add_option("--slice-z", predict_args->slice_z_m, "Height of the PNG slice in metres")
      ->capture_default_str();
  ctx.Writes(
      predict->add_option("--3dscene", predict_args->scene, "MRPT .3Dscene of the occupied cells")->type_name("FILE"));
  ctx.Writes(predict->add_option("--dynamics", predict_args->dynamics, "PNG coloured by each cell's dominant period")
                 ->type_name("FILE"));
  predict->callback([predict_args] { RunPredict(*predict_args); });

  auto loc_args = std::make_shared<LocaliseArgs>();
  auto* loc = group->add_subcommand("localise", "Recognise the place of every frame by occupancy (Hamming)");
  ctx.Reads(loc->add_option("--map", loc_args->map, "Temporal map (.evtm)")->required()->type_name("FILE"));
  AddSourceInput(*loc, loc_args->input, "Rawlog to localise", ctx);
  loc->add_option("--order", loc_args->orders, "Orders to compare: 0..4, 2 or 0,2,4")->capture_default_str();
  ctx.Reads(AddIniOption(*loc, loc_args->ini, "[temporal_registration] / [temporal_localisation], e.g. ini/temporal.ini"));
  loc->add_option("--sensor", loc_args->sensor, "Use only frames of this sensor label");
  ctx.Writes(loc->add_option("--csv", loc_args->csv, "Write per-frame results as CSV")->type_name("FILE"));
  loc->callback([loc_args, &ctx] { RunLocalise(*loc_args, ctx); });

  auto info_map = std::make_shared<std::string>();
  auto* info = group->add_subcommand("info", "Describe a temporal map");
  info->add_option("--map", *info_map, "Temporal map (.evtm)")->required()->type_name("FILE");
  info->callback([info_map] { RunInfo(*info_map); });
}

}  // namespace evermap::app
