#include "evermap/map/map_options.h"

#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "evermap/core/options_file.h"

namespace evermap::map {

using config::Range;

std::string_view ViewModeName(ViewMode mode) {
  return mode == ViewMode::kStatic ? "static" : "adaptive";
}

std::optional<ViewMode> ParseViewMode(std::string_view text) {
  if (text == "static") return ViewMode::kStatic;
  if (text == "adaptive") return ViewMode::kAdaptive;
  return std::nullopt;
}

namespace {

using config::Angle;
using config::Choice;
using config::Flag;
using config::Integer;
using config::Number;
using config::OptionTable;

const OptionTable<TeachOptions>& TeachTable() {
  using O = TeachOptions;
  static const OptionTable<O> table = {
      Number("node_spacing_m", &O::node_spacing_m, Range::OpenClosed(0, 100)),
      Integer("similarity_drop_min", &O::similarity_drop_min, Range::Closed(0, 100000)),
      Number("min_node_gap_m", &O::min_node_gap_m, Range::Closed(0, 100)),
      Number("revisit_radius_m", &O::revisit_radius_m, Range::Closed(0, 100)),
      Number("odometry_trans_std_per_sqrt_m", &O::odometry_trans_std_per_sqrt_m,
             Range::Closed(0, 10)),
      Number("odometry_rot_std_per_sqrt_m", &O::odometry_rot_std_per_sqrt_m, Range::Closed(0, 10)),
      Number("odometry_rot_std_per_sqrt_rad", &O::odometry_rot_std_per_sqrt_rad,
             Range::Closed(0, 10)),
      Number("odometry_min_trans_std_m", &O::odometry_min_trans_std_m, Range::OpenClosed(0, 10)),
      Angle("odometry_min_rot_std_deg", &O::odometry_min_rot_std_rad, Range::OpenClosed(0, 90)),
      Integer("visual_edge_min_inliers", &O::visual_edge_min_inliers, Range::Closed(1, 100000)),
      Number("visual_edge_radius_m", &O::visual_edge_radius_m, Range::Closed(0, 1000)),
      Angle("visual_yaw_std_deg", &O::visual_yaw_std_rad, Range::OpenClosed(0, 90)),
      Number("visual_range_std_m", &O::visual_range_std_m, Range::OpenClosed(0, 1000)),
      Angle("visual_direction_std_deg", &O::visual_direction_std_rad, Range::OpenClosed(0, 90)),
      Flag("optimise", &O::optimise),
  };
  return table;
}

const OptionTable<UpdateOptions>& UpdateTable() {
  using O = UpdateOptions;
  static const OptionTable<O> table = {
      Number("day_boundary_h", &O::day_boundary_h, Range::ClosedOpen(0, 24)),
      Integer("min_matches", &O::min_matches, Range::Closed(1, 100000)),
      Angle("match_inlier_threshold_deg", &O::match_inlier_threshold_rad, Range::OpenClosed(0, 45)),
      Integer("views_per_node", &O::views_per_node, Range::Closed(1, 1000)),
      Integer("history_days", &O::history_days, Range::Closed(1, 100000)),
  };
  return table;
}

const OptionTable<LocaliseOptions>& LocaliseTable() {
  using O = LocaliseOptions;
  static const OptionTable<O> table = {
      Choice("mode", &O::mode, {{"static", ViewMode::kStatic}, {"adaptive", ViewMode::kAdaptive}}),
      Flag("use_shortlist", &O::use_shortlist),
      Integer("probe_features", &O::probe_features, Range::Closed(1, 100000)),
      Integer("shortlist_size", &O::shortlist_size, Range::Closed(1, 100000)),
      Integer("min_similarity", &O::min_similarity, Range::Closed(0, 100000)),
      Integer("seed", &O::seed, Range::NonNegative()),
  };
  return table;
}

}  // namespace

TeachOptions TeachOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, TeachTable());
}

std::optional<std::string> TeachOptions::Validate() const {
  return config::ValidateOptions(*this, TeachTable())
      .Check(min_node_gap_m <= node_spacing_m, "min_node_gap_m", min_node_gap_m,
             "must be <= node_spacing_m")
      .Error();
}

UpdateOptions UpdateOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, UpdateTable());
}

std::optional<std::string> UpdateOptions::Validate() const {
  return config::ValidateOptions(*this, UpdateTable()).Error();
}

LocaliseOptions LocaliseOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, LocaliseTable());
}

std::optional<std::string> LocaliseOptions::Validate() const {
  return config::ValidateOptions(*this, LocaliseTable()).Error();
}

PipelineOptions PipelineOptionsFromIni(const config::IniFile& ini) {
  PipelineOptions o;
  config::OptionsFile(ini)
      .Read("map_teach", o.teach)
      .Read("map_update", o.update)
      .Read("map_localise", o.localise)
      .Read("memory", o.memory)
      .Read("map_graph_optimiser", o.optimiser)
      .Read("vision_matching", o.matching)
      .Read("vision_relative_pose", o.pose);
  return o;
}

}  // namespace evermap::map
