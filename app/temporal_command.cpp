// `evermap temporal build | predict | localise | info`: spectral occupancy
// octrees of the places of a site (modules/temporal).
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
#include "evermap/core/progress.h"
#include "evermap/core/text.h"
#include "evermap/temporal/exports.h"
#include "evermap/temporal/localisation.h"
#include "evermap/temporal/map_builder.h"
#include "evermap/temporal/rawlog_frames.h"
#include "temporal_eval.h"

namespace evermap::app {
namespace {

using namespace evermap::temporal;

struct TemporalConfig {
  OctreeOptions octree;
  RegistrationOptions registration;
  LocalisationOptions localisation;
};

TemporalConfig LoadTemporalConfig(const std::string& path) {
  TemporalConfig c;
  if (path.empty()) return c;
  const config::IniFile ini = config::IniFile::Load(path);
  if (auto s = ini.OptionalSection("temporal_octree")) c.octree = config::LoadOptions<OctreeOptions>(*s);
  if (auto s = ini.OptionalSection("temporal_registration")) {
    c.registration = config::LoadOptions<RegistrationOptions>(*s);
  }
  if (auto s = ini.OptionalSection("temporal_localisation")) {
    c.localisation = config::LoadOptions<LocalisationOptions>(*s);
  }
  ini.ExpectAllConsumed();
  return c;
}

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

// "0..4", "2", "0,2,4".
std::vector<int> ParseOrders(const std::string& text, int max_order) {
  std::vector<int> out;
  auto number = [&](const std::string& s) {
    int64_t v = 0;
    if (config::ParseInt(s, v) || v < 0 || v > max_order) {
      throw UsageError("--order " + config::QuoteValue(text) + ": orders must be integers in 0.." +
                       std::to_string(max_order) + " (the map's max_order)");
    }
    return static_cast<int>(v);
  };
  if (const size_t dots = text.find(".."); dots != std::string::npos) {
    const int a = number(text.substr(0, dots)), b = number(text.substr(dots + 2));
    if (a > b) throw UsageError("--order " + config::QuoteValue(text) + ": empty range");
    for (int k = a; k <= b; ++k) out.push_back(k);
    return out;
  }
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    out.push_back(number(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void PrintMemory(const PlaceMap& p) {
  const MemoryReport m = Measure(p);
  std::cout << "  " << p.name() << ": " << m.cells << " cells (" << m.dynamic_cells << " dynamic), "
            << p.stats().frames << " frames (" << p.stats().registered << " ICP-registered), "
            << p.stats().samples << " cell samples\n"
            << "    memory: octree " << Fmt("%.1f", m.node_bytes_per_cell) << " B/cell, spectral "
            << Fmt("%.2f", m.spectral_bytes_per_cell) << " B/cell + " << m.fixed_bytes
            << " B candidate table (static cell " << Fmt("%.0f", m.static_cell_bytes)
            << " B beyond the node); raw occupancy bits " << m.raw_bits / 8 << " B, compression "
            << Fmt("%.1f", m.compression_ratio) << ":1\n";
}

// ---- build -----------------------------------------------------------------
struct BuildArgs {
  std::string rawlog, places, ini, output, sensor;
};

void RunBuild(const BuildArgs& a, AppContext& ctx) {
  const TemporalConfig cfg = LoadTemporalConfig(a.ini);
  const config::IniFile places_ini = config::IniFile::Load(a.places);
  TemporalMapBuilder builder(LoadPlaces(places_ini), cfg.octree, cfg.registration);
  ProgressLine progress("temporal build", 0, ctx.ShowProgress(), "frames");
  uint64_t frames = 0, used = 0, registered = 0;
  RawlogFrameOptions ro;
  ro.range_image_decimation = cfg.octree.range_image_decimation;
  ReadRangeFrames(a.rawlog, ro, [&](const RangeFrame& f) {
    if (!a.sensor.empty() && f.sensor_label != a.sensor) return;
    const FrameOutcome out = builder.Add(f);
    ++frames;
    if (out.place >= 0) ++used;
    if (out.registered) ++registered;
    progress.Update(frames);
  });
  progress.Finish();
  if (used == 0) {
    throw DataError(a.rawlog + ": no range frame with odometry within place_radius_m of a place in " + a.places);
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
    throw UsageError("--place \"" + a.place + "\": not in " + a.map + " (places: " + names + ")");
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
    WriteOctomapBt(*place, p, a.output);
    std::cout << "wrote " << a.output << "\n";
  }
  if (!a.png.empty()) {
    WritePngSlice(*place, p, a.slice_z_m, a.png);
    std::cout << "wrote " << a.png << " (slice at z = " << a.slice_z_m << " m)\n";
  }
  if (!a.scene.empty()) {
    Write3DScene(*place, p, a.scene);
    std::cout << "wrote " << a.scene << "\n";
  }
  if (!a.dynamics.empty()) {
    WriteDynamicsPng(*place, a.dynamics);
    std::cout << "wrote " << a.dynamics << "\n";
  }
}

// ---- localise --------------------------------------------------------------
struct LocaliseArgs {
  std::string map, rawlog, ini, orders = "0..4", csv, sensor;
};

void RunLocalise(const LocaliseArgs& a, AppContext& ctx) {
  const TemporalConfig cfg = LoadTemporalConfig(a.ini);
  const TemporalMap map = LoadTemporalMap(a.map);
  const std::vector<int> orders = ParseOrders(a.orders, map.octree.max_order);
  const std::map<Ticks, std::string> labels = ReadPlaceLabels(a.rawlog);
  const Localiser localiser(map, cfg.registration, cfg.localisation);
  std::string csv = "stamp,order,truth,chosen,correct";
  for (const PlaceMap& p : map.places) csv += ",d_" + p.name();
  csv += "\n";
  std::vector<uint64_t> errors(orders.size(), 0), labelled(orders.size(), 0);
  uint64_t frames = 0;
  ProgressLine progress("temporal localise", 0, ctx.ShowProgress(), "frames");
  RawlogFrameOptions ro;
  ro.range_image_decimation = map.octree.range_image_decimation;
  ReadRangeFrames(a.rawlog, ro, [&](const RangeFrame& f) {
    if (!a.sensor.empty() && f.sensor_label != a.sensor) return;
    if (f.points_sensor.empty()) return;
    ++frames;
    progress.Update(frames);
    const auto observed = localiser.Observe(f);
    const auto label = labels.find(f.stamp);
    const std::string truth = label != labels.end() ? label->second : "";
    for (size_t k = 0; k < orders.size(); ++k) {
      const LocalisationResult r = localiser.Score(observed, ToUnixSeconds(f.stamp), orders[k]);
      const std::string chosen = r.best >= 0 ? map.places[static_cast<size_t>(r.best)].name() : "none";
      const bool correct = chosen == truth;
      if (!truth.empty()) {
        ++labelled[k];
        if (!correct) ++errors[k];
      }
      std::string line = FormatIsoUtc(f.stamp) + " order " + std::to_string(orders[k]) + ": " + chosen;
      if (!truth.empty()) line += std::string(" (truth ") + truth + (correct ? ", ok)" : ", WRONG)");
      line += " d =";
      csv += FormatIsoUtc(f.stamp) + "," + std::to_string(orders[k]) + "," + truth + "," + chosen + "," +
             (truth.empty() ? "" : correct ? "1" : "0");
      for (const PlaceScore& s : r.scores) {
        line += " " + Fmt("%.3f", s.distance);
        csv += "," + Fmt("%.4f", s.distance);
      }
      csv += "\n";
      if (ctx.verbose > 0 || !ctx.quiet) std::cout << line << "\n";
    }
  });
  progress.Finish();
  if (frames == 0) throw DataError(a.rawlog + ": no range frames");
  std::cout << "error rate per order over " << frames << " frames:\n";
  for (size_t k = 0; k < orders.size(); ++k) {
    if (labelled[k] == 0) {
      std::cout << "  order " << orders[k] << ": no labelled frames\n";
    } else {
      std::cout << "  order " << orders[k] << ": " << errors[k] << "/" << labelled[k] << " = "
                << Fmt("%.3f", static_cast<double>(errors[k]) / static_cast<double>(labelled[k])) << "\n";
    }
  }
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
                << Fmt("%.1f", p.def().pose.yaw * 180 / 3.141592653589793) << " deg)\n";
    }
  }
}

}  // namespace

void AddTemporalCommands(CLI::App& root, AppContext& ctx) {
  auto* group = root.add_subcommand("temporal", "Spectral occupancy octrees per place: build, predict, localise");
  group->require_subcommand(1);

  auto build_args = std::make_shared<BuildArgs>();
  auto* build = group->add_subcommand("build", "Build a temporal map (.evtm) from a rawlog");
  build->add_option("--rawlog", build_args->rawlog, "Input rawlog (RGB-D or 2D scans with odometry)")
      ->required()->type_name("FILE");
  build->add_option("--places", build_args->places, "Places INI (one section per place: x_m, y_m, yaw_deg)")
      ->required()->type_name("FILE");
  AddIniOption(*build, build_args->ini, "[temporal_octree] / [temporal_registration], e.g. ini/temporal.ini");
  build->add_option("--sensor", build_args->sensor, "Use only frames of this sensor label");
  AddOutputOption(*build, build_args->output, "Output map (.evtm)", true);
  build->callback([build_args, &ctx] { RunBuild(*build_args, ctx); });

  auto predict_args = std::make_shared<PredictArgs>();
  auto* predict = group->add_subcommand("predict", "Predict a place's map at a time and export it");
  predict->add_option("--map", predict_args->map, "Temporal map (.evtm)")->required()->type_name("FILE");
  predict->add_option("--place", predict_args->place, "Place name")->required();
  predict->add_option("--at", predict_args->at, "Time, UTC (e.g. 2026-11-10T12:30)")->required()->type_name("TIME");
  predict->add_option("--order", predict_args->order, "Spectral order (default: the map's max_order)");
  AddOutputOption(*predict, predict_args->output, "OctoMap binary tree (.bt, octovis)", false);
  predict->add_option("--png", predict_args->png, "PNG slice of the predicted map")->type_name("FILE");
  predict->add_option("--slice-z", predict_args->slice_z_m, "Height of the PNG slice in metres")
      ->capture_default_str();
  predict->add_option("--3dscene", predict_args->scene, "MRPT .3Dscene of the occupied cells")->type_name("FILE");
  predict->add_option("--dynamics", predict_args->dynamics, "PNG coloured by each cell's dominant period")
      ->type_name("FILE");
  predict->callback([predict_args] { RunPredict(*predict_args); });

  auto loc_args = std::make_shared<LocaliseArgs>();
  auto* loc = group->add_subcommand("localise", "Recognise the place of every frame by occupancy (Hamming)");
  loc->add_option("--map", loc_args->map, "Temporal map (.evtm)")->required()->type_name("FILE");
  loc->add_option("--rawlog", loc_args->rawlog, "Rawlog to localise")->required()->type_name("FILE");
  loc->add_option("--order", loc_args->orders, "Orders to compare: 0..4, 2 or 0,2,4")->capture_default_str();
  AddIniOption(*loc, loc_args->ini, "[temporal_registration] / [temporal_localisation], e.g. ini/temporal.ini");
  loc->add_option("--sensor", loc_args->sensor, "Use only frames of this sensor label");
  loc->add_option("--csv", loc_args->csv, "Write per-frame results as CSV")->type_name("FILE");
  loc->callback([loc_args, &ctx] { RunLocalise(*loc_args, ctx); });

  auto info_map = std::make_shared<std::string>();
  auto* info = group->add_subcommand("info", "Describe a temporal map");
  info->add_option("--map", *info_map, "Temporal map (.evtm)")->required()->type_name("FILE");
  info->callback([info_map] { RunInfo(*info_map); });
}

}  // namespace evermap::app
