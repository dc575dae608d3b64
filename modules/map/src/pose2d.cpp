#include "evermap/map/pose2d.h"

#include <cmath>

namespace evermap::map {

namespace {
double Wrap(double a) {
  // std::remainder gives [-pi, pi]; fold +pi onto -pi for a half-open range.
  const double w = std::remainder(a, 2.0 * M_PI);
  return w >= M_PI ? w - 2.0 * M_PI : w;
}
}  // namespace

Pose2D Compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.yaw);
  const double s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, Wrap(a.yaw + b.yaw)};
}

Pose2D Inverse(const Pose2D& a) {
  const double c = std::cos(a.yaw);
  const double s = std::sin(a.yaw);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, Wrap(-a.yaw)};
}

Pose2D Between(const Pose2D& a, const Pose2D& b) { return Compose(Inverse(a), b); }

double Distance(const Pose2D& a, const Pose2D& b) { return std::hypot(b.x - a.x, b.y - a.y); }

}  // namespace evermap::map
