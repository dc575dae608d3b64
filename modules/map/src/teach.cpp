#include "evermap/map/teach.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "evermap/core/error.h"
#include "evermap/core/options.h"
#include "evermap/map/graph_optimiser.h"
#include "evermap/map/view_similarity.h"

namespace evermap::map {

namespace {

void CheckKeyframes(std::span<const Keyframe> keyframes) {
  if (keyframes.empty()) throw DataError("teach: no keyframes (the run has no panoramas)");
  const vision::SphericalView& first = keyframes.front().view;
  for (size_t i = 0; i < keyframes.size(); ++i) {
    const Keyframe& k = keyframes[i];
    if (i > 0 && k.stamp < keyframes[i - 1].stamp) {
      throw DataError("teach: keyframe " + std::to_string(i) + " is older than keyframe " +
                      std::to_string(i - 1) + " (stamps must be ascending)");
    }
    if (!(k.view.camera() == first.camera()) || k.view.detector() != first.detector()) {
      throw DataError("teach: keyframe " + std::to_string(i) +
                      " has a different camera or detector than keyframe 0");
    }
  }
}

// Information of an odometry edge from the noise model.
Eigen::Matrix3d OdometryInformation(const Pose2D& delta, const TeachOptions& o) {
  const double d = std::hypot(delta.x, delta.y);
  const double turn = std::abs(delta.yaw);
  const double s_xy =
      std::max(o.odometry_min_trans_std_m, o.odometry_trans_std_per_sqrt_m * std::sqrt(d));
  const double s_yaw =
      std::max(o.odometry_min_rot_std_rad, o.odometry_rot_std_per_sqrt_m * std::sqrt(d) +
                                               o.odometry_rot_std_per_sqrt_rad * std::sqrt(turn));
  Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
  info(0, 0) = info(1, 1) = 1.0 / (s_xy * s_xy);
  info(2, 2) = 1.0 / (s_yaw * s_yaw);
  return info;
}

// A visual edge from i to j given their current poses and the verified
// relative pose (A = i's view, B = j's view); see teach.h step 5.
GraphEdge VisualEdge(NodeId from, NodeId to, const Pose2D& odo_delta,
                     const vision::RelativePose& pose, const TeachOptions& o) {
  GraphEdge e;
  e.from = from;
  e.to = to;
  e.kind = EdgeKind::kVisual;
  const double range = std::hypot(odo_delta.x, odo_delta.y);
  e.measurement.yaw = *pose.yaw_rad;
  const double w_along = 1.0 / (o.visual_range_std_m * o.visual_range_std_m);
  Eigen::Matrix2d info_xy = Eigen::Matrix2d::Identity() * w_along;
  if (pose.translation) {
    Eigen::Vector2d u(pose.translation->x(), pose.translation->y());
    if (u.norm() > 1e-9) {
      u.normalize();
      e.measurement.x = range * u.x();
      e.measurement.y = range * u.y();
      const Eigen::Vector2d v(-u.y(), u.x());
      const double s_across =
          std::max(o.odometry_min_trans_std_m, range * std::sin(o.visual_direction_std_rad));
      info_xy = w_along * u * u.transpose() + (1.0 / (s_across * s_across)) * v * v.transpose();
    } else {
      e.measurement.x = odo_delta.x;
      e.measurement.y = odo_delta.y;
    }
  } else {
    e.measurement.x = odo_delta.x;
    e.measurement.y = odo_delta.y;
  }
  e.information = Eigen::Matrix3d::Zero();
  e.information.topLeftCorner<2, 2>() = info_xy;
  e.information(2, 2) = 1.0 / (o.visual_yaw_std_rad * o.visual_yaw_std_rad);
  return e;
}

}  // namespace

TeachResult Teach(std::span<const Keyframe> keyframes, const PipelineOptions& options) {
  const TeachOptions& o = options.teach;
  config::ThrowIfInvalid(o, "teach options");
  config::ThrowIfInvalid(options.memory, "memory options");
  config::ThrowIfInvalid(options.matching, "matching options");
  config::ThrowIfInvalid(options.pose, "relative pose options");
  CheckKeyframes(keyframes);

  const uint64_t seed = options.pose.seed;
  auto similarity = [&](size_t ref, size_t query) {
    return CompareViews(keyframes[ref].view, keyframes[query].view, options.matching, options.pose,
                        seed)
        .similarity;
  };

  TeachResult result;
  TeachReport& report = result.report;
  report.keyframes = keyframes.size();

  // 1. Travelled distance.
  std::vector<double> travelled(keyframes.size(), 0.0);
  for (size_t i = 1; i < keyframes.size(); ++i) {
    travelled[i] = travelled[i - 1] + Distance(keyframes[i - 1].odometry, keyframes[i].odometry);
  }
  report.travelled_m = travelled.back();

  // 2. Node placement.
  std::vector<size_t>& nodes = report.node_keyframes;
  nodes.push_back(0);
  double due = o.node_spacing_m;
  auto is_revisit = [&](size_t c) {
    for (size_t n = 0; n + 1 < nodes.size(); ++n) {
      if (Distance(keyframes[nodes[n]].odometry, keyframes[c].odometry) <= o.revisit_radius_m &&
          similarity(nodes[n], c) >= static_cast<uint32_t>(o.visual_edge_min_inliers)) {
        return true;
      }
    }
    return false;
  };
  for (size_t i = 1; i < keyframes.size(); ++i) {
    const size_t last = nodes.back();
    if (i <= last) continue;
    std::optional<size_t> candidate;
    bool by_similarity = false;
    if (travelled[i] >= due) {
      // The keyframe nearest the due distance: i or its predecessor.
      candidate = (i - 1 > last && due - travelled[i - 1] < travelled[i] - due) ? i - 1 : i;
    } else if (o.similarity_drop_min > 0 && travelled[i] - travelled[last] >= o.min_node_gap_m &&
               similarity(last, i) < static_cast<uint32_t>(o.similarity_drop_min)) {
      candidate = i;
      by_similarity = true;
    }
    if (!candidate) continue;
    if (!by_similarity && is_revisit(*candidate)) {
      ++report.loop_revisits;
      due = travelled[*candidate] + o.node_spacing_m;
      continue;
    }
    nodes.push_back(*candidate);
    if (by_similarity) ++report.similarity_nodes;
    due = travelled[*candidate] + o.node_spacing_m;
  }

  // 3. Poses relative to node 0.
  HybridMap& map = result.map;
  map.memory_options = options.memory;
  map.created = keyframes.front().stamp;
  const Pose2D origin = keyframes[nodes.front()].odometry;
  map.graph.root = 0;
  for (size_t n = 0; n < nodes.size(); ++n) {
    map.graph.poses[static_cast<NodeId>(n)] = Between(origin, keyframes[nodes[n]].odometry);
  }

  // 4. Odometry edges.
  for (size_t n = 1; n < nodes.size(); ++n) {
    GraphEdge e;
    e.from = static_cast<NodeId>(n - 1);
    e.to = static_cast<NodeId>(n);
    e.kind = EdgeKind::kOdometry;
    e.measurement = Between(keyframes[nodes[n - 1]].odometry, keyframes[nodes[n]].odometry);
    e.information = OdometryInformation(e.measurement, o);
    map.graph.edges.push_back(e);
    ++report.odometry_edges;
  }

  // 5. Visual edges between non-consecutive nodes.
  for (size_t a = 0; a < nodes.size(); ++a) {
    for (size_t b = a + 2; b < nodes.size(); ++b) {
      const Pose2D& pa = map.graph.poses[static_cast<NodeId>(a)];
      const Pose2D& pb = map.graph.poses[static_cast<NodeId>(b)];
      if (Distance(pa, pb) > o.visual_edge_radius_m) continue;
      const ViewComparison c = CompareViews(keyframes[nodes[a]].view, keyframes[nodes[b]].view,
                                            options.matching, options.pose, seed);
      if (!c.pose.ok() || c.similarity < static_cast<uint32_t>(o.visual_edge_min_inliers)) continue;
      map.graph.edges.push_back(
          VisualEdge(static_cast<NodeId>(a), static_cast<NodeId>(b), Between(pa, pb), c.pose, o));
      ++report.visual_edges;
    }
  }

  // 6. Optimisation.
  if (o.optimise) {
    const GraphOptimiserSummary summary = OptimisePoseGraph(map.graph, options.optimiser);
    report.optimised = summary.converged;
    report.optimiser_summary = summary.termination + " (" + std::to_string(summary.iterations) +
                               " iterations, cost " + std::to_string(summary.initial_cost) +
                               " -> " + std::to_string(summary.final_cost) + ")";
  }

  // 7. Nodes.
  for (size_t n = 0; n < nodes.size(); ++n) {
    MapNode node;
    node.id = static_cast<NodeId>(n);
    node.created = keyframes[nodes[n]].stamp;
    node.static_view = keyframes[nodes[n]].view;
    node.adaptive = AdaptiveView::FromTeachView(node.static_view, options.memory);
    map.nodes.emplace(node.id, std::move(node));
  }
  return result;
}

}  // namespace evermap::map
