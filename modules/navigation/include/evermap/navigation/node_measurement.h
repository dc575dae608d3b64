// What the current panorama says about one node of the route: the relative
// pose of the current view (query, B) to the node's reference view (A), from
// the essential matrix E = [t]x R on bearing vectors (vision/relative_pose.h,
// through map::CompareViews so it is the same similarity the map uses).
//
// From R = R_AB and the unit translation t (B's centre in A's frame):
//   theta      = -yaw(R): the node's reference orientation relative to the
//                robot's heading (turning by theta aligns the robot with the
//                node's view) - the paper's theta_k / theta_j;
//   similarity = the inlier count S;
//   to_centre  = the bearing of the node's centre from the robot, in the
//                robot frame: the direction of R^T (-t);
//   passed     = whether the robot is ahead of the node along the node's
//                reference heading: t . x_A > 0.
// `theta` needs an accepted pose (kOk or kRotationOnly); `to_centre` and
// `passed` need a translation (kOk: the baseline was large enough to show).
#pragma once

#include <cstdint>
#include <optional>

#include "evermap/map/pose_graph.h"
#include "evermap/vision/matching.h"
#include "evermap/vision/relative_pose.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::navigation {

struct NodeMeasurement {
  map::NodeId node = 0;
  uint32_t similarity = 0;
  vision::PoseStatus status = vision::PoseStatus::kTooFewMatches;
  std::optional<double> theta_rad;      // in [-pi, pi)
  std::optional<double> to_centre_rad;  // in [-pi, pi)
  std::optional<bool> passed;
};

// The measurement from an already estimated relative pose.
NodeMeasurement MeasurementFromPose(map::NodeId node, const vision::RelativePose& pose);

// Matches and verifies `current` against the node's `reference` view; the
// RANSAC generator is seeded with `seed` for this call only.
NodeMeasurement MeasureNode(map::NodeId node, const vision::SphericalView& reference,
                            const vision::SphericalView& current, const vision::MatchOptions& matching,
                            const vision::RelativePoseOptions& pose, uint64_t seed);

}  // namespace evermap::navigation
