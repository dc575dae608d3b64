// `evermap map info --map M.evmap [--json]` and
// `evermap map export --map M.evmap --format json|graph|3dscene|png -o FILE`.
#include "map_inspect_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "evermap/core/error.h"
#include "evermap/core/text.h"
#include "evermap/core/time.h"
#include "evermap/export/map_export.h"
#include "evermap/map/map_bundle.h"

namespace evermap::app {
namespace {

std::string HumanBytes(uint64_t n) {
  if (n < 1024) return std::to_string(n) + " B";
  if (n < 1024 * 1024) return FormatFixed(static_cast<double>(n) / 1024.0, 1) + " KiB";
  return FormatFixed(static_cast<double>(n) / (1024.0 * 1024.0), 1) + " MiB";
}

// ---- info ------------------------------------------------------------------
struct InfoArgs {
  std::string map;
  bool json = false;
};

void RunInfo(const InfoArgs& a, AppContext& ctx) {
  const std::string location = map::LocateBundle(a.map);
  if (!std::filesystem::exists(a.map)) {
    ctx.logger.Warn(a.map + " is missing; reading " + location + ", left by an interrupted save");
  }
  const map::HybridMap m = map::LoadBundle(a.map);  // verifies everything
  const map::BundleManifest manifest = map::ReadBundleManifest(a.map);

  if (a.json) {
    std::cout << exporting::MapInfoJson(m, manifest, location);
    return;
  }
  size_t visual = 0;
  for (const auto& e : m.graph.edges) visual += e.kind == map::EdgeKind::kVisual;
  uint64_t total = 0;
  for (const auto& f : manifest.files) total += f.size;
  std::ostringstream out;
  out << "map " << location << " (bundle format " << manifest.format_version << ", saved " << manifest.saved_utc
      << " by " << manifest.creator.software << " " << manifest.creator.version << ")\n";
  out << "  taught from   " << (m.teach_source.empty() ? "-" : m.teach_source) << " at " << FormatIsoUtc(m.created)
      << "\n";
  out << "  memory        " << m.memory_options.stm_stages << " STM / " << m.memory_options.ltm_stages
      << " LTM stages\n";
  out << "  nodes         " << m.nodes.size() << " (root " << m.graph.root << "), " << manifest.ltm_features
      << " LTM + " << manifest.stm_features << " STM features\n";
  out << "  edges         " << m.graph.edges.size() << " (" << m.graph.edges.size() - visual << " odometry, "
      << visual << " visual)\n";
  out << "  applied days  " << m.applied_days.size();
  if (!m.applied_days.empty()) {
    // Day numbers count days since MRPT's epoch (1601-01-01); show their dates.
    auto date = [](int64_t day) { return FormatIsoUtc(day * 86400 * kTicksPerSecond).substr(0, 10); };
    out << " (days " << m.applied_days.front() << " .. " << m.applied_days.back() << ": "
        << date(m.applied_days.front()) << " .. " << date(m.applied_days.back()) << ")";
  }
  size_t kept = 0;
  uint64_t folded = 0;
  for (const auto& [id, node] : m.nodes) {
    kept = std::max(kept, node.days.size());
    folded = std::max(folded, node.folded.days);
  }
  if (folded > 0) {
    // [map_update] history_days: older day records are kept only as totals.
    out << "\n  history       last " << kept << " days per node, up to " << folded << " earlier days folded";
  }
  out << "\n  files        ";
  for (const auto& f : manifest.files) out << " " << f.name << " " << HumanBytes(f.size) << ",";
  out << " total " << HumanBytes(total) << "\n";
  if (!m.nodes.empty()) {
    out << "\n    node        x        y  yaw_deg  static     LTM     STM  days\n";
    char line[160];
    for (const auto& [id, node] : m.nodes) {
      const evermap::Pose2D& p = m.graph.poses.at(id);
      std::snprintf(line, sizeof line, "  %6u %8.2f %8.2f %8.1f %7zu %7zu %7zu %5zu\n", static_cast<unsigned>(id), p.x,
                    p.y, p.yaw * 180.0 / M_PI, node.static_view.size(),
                    node.adaptive.memory().Count(memory::Store::kLongTerm),
                    node.adaptive.memory().Count(memory::Store::kShortTerm), node.days.size());
      out << line;
    }
  }
  std::cout << out.str();
}

// ---- export ----------------------------------------------------------------
struct ExportArgs {
  std::string map;
  std::string format;
  std::string output;
  double sphere_radius_m = 0.5;
  bool no_stm = false;
  double pixels_per_m = 60.0;
};

void RunExport(const ExportArgs& a, AppContext& ctx) {
  const map::HybridMap m = map::LoadBundle(a.map);
  if (a.format == "json") {
    exporting::WriteMapJson(m, a.output);
  } else if (a.format == "graph") {
    exporting::WriteMapGraph(m, a.output);
  } else if (a.format == "3dscene") {
    exporting::SceneExportOptions o;
    o.sphere_radius_m = a.sphere_radius_m;
    o.include_stm = !a.no_stm;
    if (auto e = o.Validate()) throw UsageError("--sphere-radius-m: " + *e);
    exporting::WriteMapScene(m, a.output, o);
  } else {
    exporting::TopViewOptions o;
    o.pixels_per_m = a.pixels_per_m;
    if (auto e = o.Validate()) throw UsageError("--pixels-per-m: " + *e);
    exporting::WriteTopViewPng(m, a.output, o);
  }
  if (!ctx.quiet) {
    std::cout << "wrote " << a.output << " (" << a.format << ": " << m.nodes.size() << " nodes, "
              << m.graph.edges.size() << " edges)\n";
  }
}

}  // namespace

void AddMapInspectCommands(CLI::App& map_command, AppContext& ctx) {
  auto info_args = std::make_shared<InfoArgs>();
  auto* info = map_command.add_subcommand(
      "info", "Verify a map bundle and print its nodes, edges, applied days, per-node LTM/STM sizes and files");
  info->add_option("--map", info_args->map, "Map bundle directory (*.evmap)")->required()->type_name("DIR");
  AddJsonFlag(*info, info_args->json);
  info->callback([info_args, &ctx] { RunInfo(*info_args, ctx); });

  auto export_args = std::make_shared<ExportArgs>();
  auto* exp = map_command.add_subcommand(
      "export", "Export a map bundle for inspection: JSON summary, MRPT .graph, .3Dscene (nodes, edges, LTM "
                "features on spheres coloured by memory stage) or PNG top view");
  ctx.Reads(exp->add_option("--map", export_args->map, "Map bundle directory (*.evmap)")->required()->type_name("DIR"));
  exp->add_option("--format", export_args->format, "What to write")
      ->required()
      ->check(CLI::IsMember({"json", "graph", "3dscene", "png"}));
  ctx.Writes(AddOutputOption(*exp, export_args->output, "File to write (atomically)", /*required=*/true));
  exp->add_option("--sphere-radius-m", export_args->sphere_radius_m,
                  "3dscene: radius of the feature spheres around the nodes")
      ->check(CLI::Range(0.01, 100.0));
  exp->add_flag("--no-stm", export_args->no_stm, "3dscene: draw only the LTM features");
  exp->add_option("--pixels-per-m", export_args->pixels_per_m, "png: scale (reduced to fit 4000 px)")
      ->check(CLI::Range(1.0, 1000.0));
  exp->callback([export_args, &ctx] { RunExport(*export_args, ctx); });
}

}  // namespace evermap::app
