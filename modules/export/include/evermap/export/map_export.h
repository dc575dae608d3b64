// Exports of a hybrid map for people and other tools (architecture.md,
// `export`): a JSON summary, an MRPT `.3Dscene`, a PNG top view and the
// `.graph` pose graph. Every file is written atomically (core/atomic_file.h):
// a failed export never leaves a partial file. MRPT and OpenCV stay inside
// the implementation files.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "evermap/map/hybrid_map.h"
#include "evermap/map/map_bundle.h"

namespace evermap::exporting {

// ---- JSON summary ----------------------------------------------------------
// {"format": "evermap map summary", "version": 1, "teach_source", "created_utc",
//  "memory": {"stm_stages", "ltm_stages"}, "applied_days": [...], "root",
//  "nodes": [{"id", "pose": {"x", "y", "yaw_deg"}, "created_utc",
//             "static_features", "ltm", "stm", "ltm_per_stage": [S1..Sr],
//             "stm_per_stage": [S1..Sn], "days": [{"day", "view_time_utc",
//             "static_matches", "adaptive_matches", "yaw_deg", "added",
//             "promoted", "forgotten", "ltm", "stm"}] (the kept records),
//             "folded_days": {"days", "first_day", "last_day", "static_matches",
//             "adaptive_matches", "added", "promoted", "forgotten"} (the
//             records beyond [map_update] history_days: count, span, sums)}],
//  "edges": [{"from", "to", "kind": "odometry"|"visual",
//             "measurement": {"x", "y", "yaw_deg"}, "information": 3x3 rows}]}
std::string MapSummaryJson(const map::HybridMap& map);
void WriteMapJson(const map::HybridMap& map, const std::string& path);

// ---- JSON description of a bundle (`map info --json`) ------------------------
// {"format": "evermap map info", "version": 1, "map" (location), "format_version",
//  "saved_utc", "created_by", "teach_source", "created_utc", "memory", "nodes" (count),
//  "edges": {"total", "odometry", "visual"}, "root", "applied_days", "ltm_features",
//  "stm_features", "files": {name: {"size", "sha256"}}, "total_bytes",
//  "node_table": [node objects exactly as in the summary above]}.
// One schema per object: a node is described the same way by both documents.
std::string MapInfoJson(const map::HybridMap& map, const map::BundleManifest& manifest,
                        const std::string& location);

// ---- .3Dscene (mrpt::opengl::COpenGLScene, serialized) --------------------
// Per node: a small box at its pose (named "node <id>"), a text label
// ("n<id>"), and its LTM (and optionally STM) features as a coloured point
// cloud ("features <id>") on a sphere of `sphere_radius_m` around the node's
// camera: bearing vectors are camera-frame directions, rotated by the node's
// yaw into the map frame. Colours by memory stage: LTM S1 bright green down
// to dark green at Sr; STM in orange, S1 bright to Sn dark. Edges are two
// line sets, "odometry edges" (grey) and "visual edges" (blue).
struct SceneExportOptions {
  double sphere_radius_m = 0.5;
  double camera_height_m = 0.6;  // sphere centre above the floor
  double node_size_m = 0.12;     // edge length of the node boxes
  bool include_stm = true;
  float point_size_px = 3.0f;
  // The first violated rule ("<field> = <value>: must be ..."), or nullopt.
  std::optional<std::string> Validate() const;
};
// The functions below throw ConfigError for options that do not validate.
// Objects in the scene: 2 edge sets + 3 per node.
size_t SceneObjectCount(const map::HybridMap& map);
std::vector<uint8_t> EncodeMapScene(const map::HybridMap& map, const SceneExportOptions& options = {});
void WriteMapScene(const map::HybridMap& map, const std::string& path,
                   const SceneExportOptions& options = {});

// ---- PNG top view -----------------------------------------------------------
// x to the right, y up; nodes as circles with a heading tick, labelled
// "<id> L<ltm>/S<stm>"; edges coloured by kind (odometry grey, visual
// blue); a 1 m grid, a scale bar and a legend. The map spans the image
// between margin_px on the left and bottom, margin_px + 20 px (legend) at the
// top and margin_px + 130 px (labels) on the right.
struct TopViewOptions {
  double pixels_per_m = 60.0;  // reduced automatically to fit max_size_px
  int margin_px = 60;
  int max_size_px = 4000;
  std::optional<std::string> Validate() const;
};
struct TopViewSize {
  int width = 0;
  int height = 0;
  double pixels_per_m = 0.0;  // the scale actually used
};
TopViewSize ComputeTopViewSize(const map::HybridMap& map, const TopViewOptions& options = {});
// PNG file bytes. IoError if OpenCV cannot encode.
std::vector<uint8_t> RenderTopViewPng(const map::HybridMap& map, const TopViewOptions& options = {});
void WriteTopViewPng(const map::HybridMap& map, const std::string& path, const TopViewOptions& options = {});

// ---- .graph -----------------------------------------------------------------
// The pose graph (map/graph_file.h).
void WriteMapGraph(const map::HybridMap& map, const std::string& path);

}  // namespace evermap::exporting
