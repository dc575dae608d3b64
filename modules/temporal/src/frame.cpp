#include "evermap/temporal/frame.h"

namespace evermap::temporal {

Eigen::Isometry3d ToIsometry(const Pose2D& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
  return t;
}

Cloud RangeFrame::PointsOnRobot() const {
  Cloud out;
  out.reserve(points_sensor.size());
  const Eigen::Isometry3f t = sensor_on_robot.cast<float>();
  for (const Eigen::Vector3f& p : points_sensor) out.push_back(t * p);
  return out;
}

}  // namespace evermap::temporal
