// Teach: builds a hybrid map from one run (Dayoub et al. §3, the day-1 teach
// run; architecture.md "teach").
//
// Steps (Teach):
//  1. Travelled distance: the sum of the odometry displacements between
//     consecutive keyframes.
//  2. Node placement: the first keyframe is node 0. A node is due every
//     node_spacing_m of travelled distance after the last node; it takes the
//     keyframe whose travelled distance is nearest the due distance (the
//     panorama nearest the node's centre). A node is also placed early when
//     the similarity of a keyframe to the last node's view drops below
//     similarity_drop_min (if enabled) at least min_node_gap_m after it. A due
//     node is skipped when its keyframe lies within revisit_radius_m of an
//     earlier node (not the last) and matches it with at least
//     visual_edge_min_inliers: the run is closing a loop.
//  3. Poses: the nodes' odometry poses relative to node 0 (the root).
//  4. Odometry edges between consecutive nodes, information from the noise
//     model sigma = max(floor, k_m sqrt(distance) + k_rad sqrt(|turn|)).
//  5. Visual edges between non-consecutive nodes at most visual_edge_radius_m
//     apart whose views match with >= visual_edge_min_inliers verified
//     matches (EstimateRelativePose, planar). Yaw: measured. Translation:
//     vision gives only its direction, so the measurement is that direction
//     scaled by the current (odometry) distance of the two nodes, with a weak
//     information along it (visual_range_std_m) and a stronger one across it
//     (distance * sin(visual_direction_std)); a rotation-only result keeps
//     the odometry translation with the weak information in both axes. This
//     includes the loop closure between the last and the first node.
//  6. Optimisation of the pose graph (graph_optimiser.h) when enabled.
//  7. Nodes: static view = adaptive initial view = the teach view
//     (AdaptiveView::FromTeachView: all features in LTM at S1).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "evermap/map/hybrid_map.h"
#include "evermap/map/keyframe.h"
#include "evermap/map/map_options.h"

namespace evermap::map {

struct TeachReport {
  size_t keyframes = 0;
  double travelled_m = 0.0;
  std::vector<size_t> node_keyframes;  // keyframe index of node i
  size_t odometry_edges = 0;
  size_t visual_edges = 0;
  size_t loop_revisits = 0;     // due nodes skipped as revisits
  size_t similarity_nodes = 0;  // nodes placed by a similarity drop
  bool optimised = false;
  std::string optimiser_summary;  // empty when not optimised
};

struct TeachResult {
  HybridMap map;
  TeachReport report;
};

// DataError if there are no keyframes, stamps are not ascending, or the
// views' cameras / detectors differ. ConfigError for invalid options.
TeachResult Teach(std::span<const Keyframe> keyframes, const PipelineOptions& options);

}  // namespace evermap::map
