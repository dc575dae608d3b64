#include "evermap/navigation/node_measurement.h"

#include <cmath>

#include "evermap/core/angles.h"
#include "evermap/map/view_similarity.h"

namespace evermap::navigation {

NodeMeasurement MeasurementFromPose(map::NodeId node, const vision::RelativePose& pose) {
  NodeMeasurement m;
  m.node = node;
  m.status = pose.status;
  m.similarity = map::SimilarityOf(pose);
  if (pose.ok() && pose.yaw_rad) m.theta_rad = WrapToPi(-*pose.yaw_rad);
  if (pose.status == vision::PoseStatus::kOk && pose.rotation && pose.translation) {
    const Eigen::Vector3d to_centre = pose.rotation->transpose() * (-*pose.translation);
    m.to_centre_rad = WrapToPi(std::atan2(to_centre.y(), to_centre.x()));
    m.passed = pose.translation->x() > 0.0;
  }
  return m;
}

NodeMeasurement MeasureNode(map::NodeId node, const vision::SphericalView& reference,
                            const vision::SphericalView& current, const vision::MatchOptions& matching,
                            const vision::RelativePoseOptions& pose, uint64_t seed) {
  return MeasurementFromPose(node, map::CompareViews(reference, current, matching, pose, seed).pose);
}

}  // namespace evermap::navigation
