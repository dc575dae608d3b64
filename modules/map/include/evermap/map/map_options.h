// Options of the map pipelines (teach, daily update, localisation), one
// struct per component, read from ini/map.ini with the strict reader
// (core/options.h pattern: FromConfig + Validate).
//
//   [map_teach]     TeachOptions     node placement, odometry noise model,
//                                    visual edges, optimisation
//   [map_update]    UpdateOptions    the daily ("sleep") update
//   [map_localise]  LocaliseOptions  which reference views, shortlist
//   [memory]        memory::MemoryOptions (memory_options.h)
//   [map_graph_optimiser] GraphOptimiserOptions (graph_optimiser.h)
// The pipelines also take vision::MatchOptions ([vision_matching]) and
// vision::RelativePoseOptions ([vision_relative_pose]); PipelineOptions
// gathers everything one run needs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "evermap/map/graph_optimiser.h"
#include "evermap/memory/memory_options.h"
#include "evermap/vision/matching.h"
#include "evermap/vision/relative_pose.h"

namespace evermap::config {
class IniFile;
class IniSection;
}  // namespace evermap::config

namespace evermap::map {

struct TeachOptions {
  // A node every node_spacing_m of travelled odometry distance.
  double node_spacing_m = 2.0;
  // ... or earlier, when the similarity (verified matches) of a panorama to
  // the last node's view drops below similarity_drop_min (0 disables), but
  // never closer than min_node_gap_m (travelled) to the last node.
  int similarity_drop_min = 0;
  double min_node_gap_m = 0.5;
  // A node due by spacing is not placed when its panorama lies within
  // revisit_radius_m (odometry) of an earlier node other than the last one
  // and matches that node's view with >= visual_edge_min_inliers: the run is
  // revisiting a place (the end of a loop), which becomes a visual edge.
  double revisit_radius_m = 1.0;
  // Odometry edge noise: standard deviations grow with the square root of
  // the distance driven / angle turned between the nodes, plus a floor.
  double odometry_trans_std_per_sqrt_m = 0.03;
  double odometry_rot_std_per_sqrt_m = 0.02;    // rad per sqrt(m)
  double odometry_rot_std_per_sqrt_rad = 0.03;  // rad per sqrt(rad)
  double odometry_min_trans_std_m = 0.01;
  double odometry_min_rot_std_rad = 0.0087266462599716477;  // 0.5 deg (key _deg)
  // Visual edges between non-consecutive nodes whose views match with at
  // least visual_edge_min_inliers verified matches, for node pairs at most
  // visual_edge_radius_m apart (odometry estimate).
  int visual_edge_min_inliers = 30;
  double visual_edge_radius_m = 6.0;
  double visual_yaw_std_rad = 0.034906585039886591;  // 2 deg (key _deg)
  // The translation's direction is measured, its length is not: the length is
  // the odometry estimate with std visual_range_std_m; across the direction
  // the std is distance * sin(visual_direction_std).
  double visual_range_std_m = 1.0;
  double visual_direction_std_rad = 0.17453292519943295;  // 10 deg (key _deg)
  bool optimise = true;  // run the pose-graph optimiser after building

  static TeachOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

struct UpdateOptions {
  // Days run from day_boundary_h to day_boundary_h (UTC hours).
  double day_boundary_h = 4.0;
  // A day's view is used for a node only with at least this similarity
  // (verified matches) to the node's reference (LTM) view.
  int min_matches = 30;
  // A transferred day feature is matched to a stored one when the
  // descriptors match and their bearings agree with the epipolar geometry
  // re-estimated in the node frame within this threshold.
  double match_inlier_threshold_rad = 0.026179938779914941;  // 1.5 deg (key _deg)
  // How many of the day's views of a node count as its detections (the
  // paper: 1, the best view). With K > 1 the node's K best-matching views of
  // the day (those localised to it, each with >= min_matches) are all matched
  // against the stored features: a stored feature seen in any of them counts
  // as detected, so what the robot sees on its way to and from the node
  // keeps its features in memory. New features still come only from the best
  // view, so the reference view stays the one seen from near the node centre.
  // Default 5: in the eight-week experiment (README) adaptive / static rose
  // from 1.17 (K = 1) to 1.44 (3), 1.48 (5) and 1.48 (every view) at the
  // best view and from 1.16 to 1.40 along the path; 5 is where it saturates.
  int views_per_node = 5;
  // Day records (node.h DayRecord) kept per node: after an update a node
  // keeps its latest history_days records, older ones are folded into its
  // FoldedDays summary (count, first / last day, summed counters), so a
  // bundle does not grow with the map's age. 90 covers the eight-week
  // (56-day) episodic experiment, whose reports read every record.
  int history_days = 90;

  static UpdateOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

enum class ViewMode { kStatic, kAdaptive };
std::string_view ViewModeName(ViewMode mode);
// "static" | "adaptive"; nullopt otherwise.
std::optional<ViewMode> ParseViewMode(std::string_view text);

struct LocaliseOptions {
  ViewMode mode = ViewMode::kAdaptive;  // key mode = static | adaptive
  // Two-pass matching (view_shortlist.h) when the map has more nodes than
  // shortlist_size; otherwise every node is verified.
  bool use_shortlist = true;
  int probe_features = 128;
  int shortlist_size = 8;
  // Results below this similarity name no node.
  int min_similarity = 10;
  uint64_t seed = 1;  // RANSAC generator, re-seeded for every query

  static LocaliseOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

// Everything one pipeline run needs.
struct PipelineOptions {
  TeachOptions teach;
  UpdateOptions update;
  LocaliseOptions localise;
  memory::MemoryOptions memory;
  GraphOptimiserOptions optimiser;
  vision::MatchOptions matching;
  vision::RelativePoseOptions pose;
};

// Reads the sections present in `ini` ([map_teach], [map_update],
// [map_localise], [memory], [map_graph_optimiser], [vision_matching],
// [vision_relative_pose]);
// absent ones keep their defaults. ConfigError naming file, section and key
// for a bad value. Does not call ExpectAllConsumed.
PipelineOptions PipelineOptionsFromIni(const config::IniFile& ini);

}  // namespace evermap::map
