#include "evermap/temporal/frame.h"

#include <cmath>
#include <numbers>

namespace evermap::temporal {

double WrapAngle(double rad) {
  double a = std::remainder(rad, 2 * std::numbers::pi);
  if (a <= -std::numbers::pi) a += 2 * std::numbers::pi;
  return a;
}

Eigen::Isometry3d Pose2D::ToIsometry() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  return t;
}

Pose2D Pose2D::Compose(const Pose2D& o) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {x_m + c * o.x_m - s * o.y_m, y_m + s * o.x_m + c * o.y_m, WrapAngle(yaw_rad + o.yaw_rad)};
}

Pose2D Pose2D::Inverse() const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {-(c * x_m + s * y_m), -(-s * x_m + c * y_m), WrapAngle(-yaw_rad)};
}

Cloud RangeFrame::PointsOnRobot() const {
  Cloud out;
  out.reserve(points_sensor.size());
  const Eigen::Isometry3f t = sensor_on_robot.cast<float>();
  for (const Eigen::Vector3f& p : points_sensor) out.push_back(t * p);
  return out;
}

}  // namespace evermap::temporal
