#include "evermap/core/pose2d.h"

#include <cmath>

namespace evermap {

Pose2D Compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.yaw);
  const double s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, WrapToPi(a.yaw + b.yaw)};
}

Pose2D Inverse(const Pose2D& a) {
  const double c = std::cos(a.yaw);
  const double s = std::sin(a.yaw);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, WrapToPi(-a.yaw)};
}

Pose2D Between(const Pose2D& a, const Pose2D& b) { return Compose(Inverse(a), b); }

double Distance(const Pose2D& a, const Pose2D& b) { return std::hypot(b.x - a.x, b.y - a.y); }

}  // namespace evermap
