#include "evermap/map/map_options.h"

#include <numbers>

#include "evermap/core/ini.h"
#include "evermap/core/options.h"

namespace evermap::map {

using config::Range;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

TeachOptions TeachOptions::FromConfig(const config::IniSection& s) {
  TeachOptions o;
  o.node_spacing_m = s.GetDouble("node_spacing_m", o.node_spacing_m, Range::OpenClosed(0, 100));
  o.similarity_drop_min = static_cast<int>(
      s.GetInt("similarity_drop_min", o.similarity_drop_min, Range::Closed(0, 100000)));
  o.min_node_gap_m = s.GetDouble("min_node_gap_m", o.min_node_gap_m, Range::Closed(0, 100));
  o.revisit_radius_m = s.GetDouble("revisit_radius_m", o.revisit_radius_m, Range::Closed(0, 100));
  o.odometry_trans_std_per_sqrt_m = s.GetDouble(
      "odometry_trans_std_per_sqrt_m", o.odometry_trans_std_per_sqrt_m, Range::Closed(0, 10));
  o.odometry_rot_std_per_sqrt_m = s.GetDouble("odometry_rot_std_per_sqrt_m",
                                              o.odometry_rot_std_per_sqrt_m, Range::Closed(0, 10));
  o.odometry_rot_std_per_sqrt_rad = s.GetDouble(
      "odometry_rot_std_per_sqrt_rad", o.odometry_rot_std_per_sqrt_rad, Range::Closed(0, 10));
  o.odometry_min_trans_std_m =
      s.GetDouble("odometry_min_trans_std_m", o.odometry_min_trans_std_m, Range::OpenClosed(0, 10));
  o.odometry_min_rot_std_rad =
      s.GetAngleDeg("odometry_min_rot_std_deg", 0.5, Range::OpenClosed(0, 90));
  o.visual_edge_min_inliers = static_cast<int>(
      s.GetInt("visual_edge_min_inliers", o.visual_edge_min_inliers, Range::Closed(1, 100000)));
  o.visual_edge_radius_m =
      s.GetDouble("visual_edge_radius_m", o.visual_edge_radius_m, Range::Closed(0, 1000));
  o.visual_yaw_std_rad = s.GetAngleDeg("visual_yaw_std_deg", 2.0, Range::OpenClosed(0, 90));
  o.visual_range_std_m =
      s.GetDouble("visual_range_std_m", o.visual_range_std_m, Range::OpenClosed(0, 1000));
  o.visual_direction_std_rad =
      s.GetAngleDeg("visual_direction_std_deg", 10.0, Range::OpenClosed(0, 90));
  o.optimise = s.GetBool("optimise", o.optimise);
  return o;
}

std::optional<std::string> TeachOptions::Validate() const {
  return config::Validator()
      .CheckRange("node_spacing_m", node_spacing_m, Range::OpenClosed(0, 100))
      .CheckRange("similarity_drop_min", similarity_drop_min, Range::Closed(0, 100000))
      .CheckRange("min_node_gap_m", min_node_gap_m, Range::Closed(0, 100))
      .Check(min_node_gap_m <= node_spacing_m, "min_node_gap_m", min_node_gap_m,
             "must be <= node_spacing_m")
      .CheckRange("revisit_radius_m", revisit_radius_m, Range::Closed(0, 100))
      .CheckRange("odometry_trans_std_per_sqrt_m", odometry_trans_std_per_sqrt_m,
                  Range::Closed(0, 10))
      .CheckRange("odometry_rot_std_per_sqrt_m", odometry_rot_std_per_sqrt_m, Range::Closed(0, 10))
      .CheckRange("odometry_rot_std_per_sqrt_rad", odometry_rot_std_per_sqrt_rad,
                  Range::Closed(0, 10))
      .CheckRange("odometry_min_trans_std_m", odometry_min_trans_std_m, Range::OpenClosed(0, 10))
      .CheckRange("odometry_min_rot_std_rad", odometry_min_rot_std_rad,
                  Range::OpenClosed(0, 90 * kDeg))
      .CheckRange("visual_edge_min_inliers", visual_edge_min_inliers, Range::Closed(1, 100000))
      .CheckRange("visual_edge_radius_m", visual_edge_radius_m, Range::Closed(0, 1000))
      .CheckRange("visual_yaw_std_rad", visual_yaw_std_rad, Range::OpenClosed(0, 90 * kDeg))
      .CheckRange("visual_range_std_m", visual_range_std_m, Range::OpenClosed(0, 1000))
      .CheckRange("visual_direction_std_rad", visual_direction_std_rad,
                  Range::OpenClosed(0, 90 * kDeg))
      .Error();
}

UpdateOptions UpdateOptions::FromConfig(const config::IniSection& s) {
  UpdateOptions o;
  o.day_boundary_h = s.GetDouble("day_boundary_h", o.day_boundary_h, Range::ClosedOpen(0, 24));
  o.min_matches =
      static_cast<int>(s.GetInt("min_matches", o.min_matches, Range::Closed(1, 100000)));
  o.match_inlier_threshold_rad =
      s.GetAngleDeg("match_inlier_threshold_deg", 1.5, Range::OpenClosed(0, 45));
  return o;
}

std::optional<std::string> UpdateOptions::Validate() const {
  return config::Validator()
      .CheckRange("day_boundary_h", day_boundary_h, Range::ClosedOpen(0, 24))
      .CheckRange("min_matches", min_matches, Range::Closed(1, 100000))
      .CheckRange("match_inlier_threshold_rad", match_inlier_threshold_rad,
                  Range::OpenClosed(0, 45 * kDeg))
      .Error();
}

std::string_view ViewModeName(ViewMode mode) {
  return mode == ViewMode::kStatic ? "static" : "adaptive";
}

std::optional<ViewMode> ParseViewMode(std::string_view text) {
  if (text == "static") return ViewMode::kStatic;
  if (text == "adaptive") return ViewMode::kAdaptive;
  return std::nullopt;
}

LocaliseOptions LocaliseOptions::FromConfig(const config::IniSection& s) {
  LocaliseOptions o;
  o.mode = *ParseViewMode(s.GetChoice("mode", {"static", "adaptive"}, ViewModeName(o.mode)));
  o.use_shortlist = s.GetBool("use_shortlist", o.use_shortlist);
  o.probe_features =
      static_cast<int>(s.GetInt("probe_features", o.probe_features, Range::Closed(1, 100000)));
  o.shortlist_size =
      static_cast<int>(s.GetInt("shortlist_size", o.shortlist_size, Range::Closed(1, 100000)));
  o.min_similarity =
      static_cast<int>(s.GetInt("min_similarity", o.min_similarity, Range::Closed(0, 100000)));
  o.seed =
      static_cast<uint64_t>(s.GetInt("seed", static_cast<int64_t>(o.seed), Range::NonNegative()));
  return o;
}

std::optional<std::string> LocaliseOptions::Validate() const {
  return config::Validator()
      .CheckRange("probe_features", probe_features, Range::Closed(1, 100000))
      .CheckRange("shortlist_size", shortlist_size, Range::Closed(1, 100000))
      .CheckRange("min_similarity", min_similarity, Range::Closed(0, 100000))
      .Error();
}

PipelineOptions PipelineOptionsFromIni(const config::IniFile& ini) {
  PipelineOptions o;
  if (auto s = ini.OptionalSection("map_teach")) o.teach = config::LoadOptions<TeachOptions>(*s);
  if (auto s = ini.OptionalSection("map_update")) o.update = config::LoadOptions<UpdateOptions>(*s);
  if (auto s = ini.OptionalSection("map_localise")) {
    o.localise = config::LoadOptions<LocaliseOptions>(*s);
  }
  if (auto s = ini.OptionalSection("memory"))
    o.memory = config::LoadOptions<memory::MemoryOptions>(*s);
  if (auto s = ini.OptionalSection("map_graph_optimiser")) {
    o.optimiser = config::LoadOptions<GraphOptimiserOptions>(*s);
  }
  if (auto s = ini.OptionalSection("vision_matching")) {
    o.matching = config::LoadOptions<vision::MatchOptions>(*s);
  }
  if (auto s = ini.OptionalSection("vision_relative_pose")) {
    o.pose = config::LoadOptions<vision::RelativePoseOptions>(*s);
  }
  return o;
}

}  // namespace evermap::map
