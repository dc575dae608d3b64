#include "evermap/sim/footprint.h"

#include <algorithm>
#include <cmath>

namespace evermap::sim {

std::vector<Obstacle2D> Footprint(const Scene& scene, double z_min, double z_max) {
  std::vector<Obstacle2D> out;
  out.reserve(scene.boxes.size());
  for (const Box& box : scene.boxes) {
    const double bottom = box.centre.z() - box.half_size.z();
    const double top = box.centre.z() + box.half_size.z();
    if (top <= z_min || bottom >= z_max) continue;
    out.push_back({box.centre.head<2>(), box.half_size.head<2>(), box.yaw, box.object_id});
  }
  return out;
}

double DistanceTo(const Obstacle2D& o, const Eigen::Vector2d& p) {
  // Point into the rectangle's frame, then the distance to an axis-aligned box.
  const Eigen::Vector2d d = p - o.centre;
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const double ex = std::max(0.0, std::abs(local.x()) - o.half_size.x());
  const double ey = std::max(0.0, std::abs(local.y()) - o.half_size.y());
  return std::hypot(ex, ey);
}

std::optional<Obstacle2D> FirstOverlap(const std::vector<Obstacle2D>& obstacles,
                                       const Eigen::Vector2d& p, double radius) {
  for (const Obstacle2D& o : obstacles) {
    // Cheap reject on the bounding circle first.
    if ((p - o.centre).norm() > radius + o.half_size.norm()) continue;
    if (DistanceTo(o, p) < radius) return o;
  }
  return std::nullopt;
}

}  // namespace evermap::sim
