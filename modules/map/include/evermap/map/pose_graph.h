// The global level of the hybrid map: node poses and the relative-pose
// constraints between them, as plain values. The MRPT pose graph
// (mrpt::graphs::CNetworkOfPoses2DInf) is built from it where MRPT is needed
// (the .graph file, graph_file.h); the Ceres optimiser works on it directly
// (graph_optimiser.h). Node annotations live in the node table (node.h), not
// here: MRPT's optimisers rebuild node containers and drop annotations.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <vector>

#include "evermap/core/pose2d.h"

namespace evermap::map {

using NodeId = uint32_t;

enum class EdgeKind : uint8_t {
  kOdometry = 0,  // consecutive nodes of a run, from wheel odometry
  kVisual = 1,    // two nodes whose views match (relative pose from vision)
};

struct GraphEdge {
  NodeId from = 0;
  NodeId to = 0;
  EdgeKind kind = EdgeKind::kOdometry;
  Pose2D measurement;  // pose of `to` in `from`'s frame
  // Information matrix (inverse covariance) of (x, y, yaw), symmetric
  // positive definite.
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  friend bool operator==(const GraphEdge&, const GraphEdge&) = default;
};

struct PoseGraph {
  NodeId root = 0;                  // held fixed by the optimiser
  std::map<NodeId, Pose2D> poses;   // node id -> pose in the map frame
  std::vector<GraphEdge> edges;
  friend bool operator==(const PoseGraph&, const PoseGraph&) = default;
};

}  // namespace evermap::map
