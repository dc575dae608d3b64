#include <nlohmann/json.hpp>

#include <cmath>

#include "evermap/core/atomic_file.h"
#include "evermap/core/time.h"
#include "evermap/export/map_export.h"
#include "evermap/map/graph_file.h"

namespace evermap::exporting {
namespace {

using json = nlohmann::ordered_json;

double Deg(double rad) { return rad * 180.0 / M_PI; }

// Features per stage (index 0 = S1) of one store.
json PerStage(const memory::FeatureMemory& memory, memory::Store store, int stages) {
  std::vector<uint64_t> counts(static_cast<size_t>(stages), 0);
  for (const memory::MemoryEntry& e : memory.entries()) {
    if (e.state.store == store && e.state.stage >= 1 && e.state.stage <= stages) ++counts[e.state.stage - 1];
  }
  return counts;
}

json FoldedJson(const map::FoldedDays& f) {
  return {{"days", f.days},
          {"first_day", f.first_day},
          {"last_day", f.last_day},
          {"static_matches", f.static_matches},
          {"adaptive_matches", f.adaptive_matches},
          {"added", f.added},
          {"promoted", f.promoted},
          {"forgotten", f.forgotten}};
}

json NodeJson(const map::MapNode& node, const evermap::Pose2D& pose, const memory::MemoryOptions& options) {
  const memory::FeatureMemory& memory = node.adaptive.memory();
  json days = json::array();
  for (const map::DayRecord& d : node.days) {
    days.push_back({{"day", d.day},
                    {"view_time_utc", FormatIsoUtc(d.view_time)},
                    {"static_matches", d.static_matches},
                    {"adaptive_matches", d.adaptive_matches},
                    {"yaw_deg", Deg(d.yaw_rad)},
                    {"added", d.added},
                    {"promoted", d.promoted},
                    {"forgotten", d.forgotten},
                    {"ltm", d.ltm_size},
                    {"stm", d.stm_size}});
  }
  return {{"id", node.id},
          {"pose", {{"x", pose.x}, {"y", pose.y}, {"yaw_deg", Deg(pose.yaw)}}},
          {"created_utc", FormatIsoUtc(node.created)},
          {"static_features", node.static_view.size()},
          {"ltm", memory.Count(memory::Store::kLongTerm)},
          {"stm", memory.Count(memory::Store::kShortTerm)},
          {"ltm_per_stage", PerStage(memory, memory::Store::kLongTerm, options.ltm_stages)},
          {"stm_per_stage", PerStage(memory, memory::Store::kShortTerm, options.stm_stages)},
          {"days", days},
          {"folded_days", FoldedJson(node.folded)}};
}

}  // namespace

std::string MapSummaryJson(const map::HybridMap& map) {
  json nodes = json::array();
  for (const auto& [id, node] : map.nodes) {
    nodes.push_back(NodeJson(node, map.graph.poses.at(id), map.memory_options));
  }
  json edges = json::array();
  for (const map::GraphEdge& e : map.graph.edges) {
    json info = json::array();
    for (int r = 0; r < 3; ++r) info.push_back({e.information(r, 0), e.information(r, 1), e.information(r, 2)});
    edges.push_back({{"from", e.from},
                     {"to", e.to},
                     {"kind", e.kind == map::EdgeKind::kVisual ? "visual" : "odometry"},
                     {"measurement", {{"x", e.measurement.x}, {"y", e.measurement.y}, {"yaw_deg", Deg(e.measurement.yaw)}}},
                     {"information", info}});
  }
  const json j = {{"format", "evermap map summary"},
                  {"version", 1},
                  {"teach_source", map.teach_source},
                  {"created_utc", FormatIsoUtc(map.created)},
                  {"memory", {{"stm_stages", map.memory_options.stm_stages}, {"ltm_stages", map.memory_options.ltm_stages}}},
                  {"applied_days", map.applied_days},
                  {"root", map.graph.root},
                  {"nodes", nodes},
                  {"edges", edges}};
  return j.dump(2) + "\n";
}

std::string MapInfoJson(const map::HybridMap& map, const map::BundleManifest& manifest,
                        const std::string& location) {
  size_t visual = 0;
  for (const auto& e : map.graph.edges) visual += e.kind == map::EdgeKind::kVisual;
  json files = json::object();
  uint64_t total = 0;
  for (const auto& f : manifest.files) {
    files[f.name] = {{"size", f.size}, {"sha256", f.sha256}};
    total += f.size;
  }
  json nodes = json::array();
  for (const auto& [id, node] : map.nodes) {
    nodes.push_back(NodeJson(node, map.graph.poses.at(id), map.memory_options));
  }
  const json j = {
      {"format", "evermap map info"},
      {"version", 1},
      {"map", location},
      {"format_version", manifest.format_version},
      {"saved_utc", manifest.saved_utc},
      {"created_by", manifest.creator.software + " " + manifest.creator.version},
      {"teach_source", map.teach_source},
      {"created_utc", FormatIsoUtc(map.created)},
      {"memory", {{"stm_stages", map.memory_options.stm_stages}, {"ltm_stages", map.memory_options.ltm_stages}}},
      {"nodes", map.nodes.size()},
      {"edges", {{"total", map.graph.edges.size()}, {"odometry", map.graph.edges.size() - visual}, {"visual", visual}}},
      {"root", map.graph.root},
      {"applied_days", map.applied_days},
      {"ltm_features", manifest.ltm_features},
      {"stm_features", manifest.stm_features},
      {"files", files},
      {"total_bytes", total},
      {"node_table", nodes}};
  return j.dump(2) + "\n";
}

void WriteMapJson(const map::HybridMap& map, const std::string& path) {
  WriteFileAtomically(path, MapSummaryJson(map));
}

void WriteMapGraph(const map::HybridMap& map, const std::string& path) { map::WriteGraphFile(map.graph, path); }

}  // namespace evermap::exporting
