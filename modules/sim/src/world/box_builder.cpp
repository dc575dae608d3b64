#include "world/box_builder.h"

#include <algorithm>
#include <cmath>

namespace evermap::sim::world {

Eigen::Vector2d Pose2::ToWorld(const Eigen::Vector2d& local) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {x + c * local.x() - s * local.y(), y + s * local.x() + c * local.y()};
}

Pose2 Pose2::Compose(const Pose2& local) const {
  const Eigen::Vector2d p = ToWorld({local.x, local.y});
  return {p.x(), p.y(), yaw + local.yaw};
}

Material Mat(Texture texture, float r, float g, float b, std::uint32_t seed,
             float pattern_scale_m) {
  Material m;
  m.texture = texture;
  m.albedo = {r, g, b};
  m.seed = seed;
  m.pattern_scale_m = pattern_scale_m;
  return m;
}

Box LocalBox(const Pose2& frame, const Eigen::Vector3d& local_centre, const Eigen::Vector3d& half,
             const Material& material, std::uint32_t object_id, double local_yaw) {
  Box b;
  const Eigen::Vector2d xy = frame.ToWorld(local_centre.head<2>());
  b.centre = {xy.x(), xy.y(), local_centre.z()};
  b.half_size = half;
  b.yaw = frame.yaw + local_yaw;
  b.material = material;
  b.object_id = object_id;
  return b;
}

Box AxisBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Material& material,
            std::uint32_t object_id) {
  Box b;
  b.centre = 0.5 * (lo + hi);
  b.half_size = 0.5 * (hi - lo);
  b.material = material;
  b.object_id = object_id;
  return b;
}

double FootprintDistance(const Box& box, const Eigen::Vector2d& p) {
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  const Eigen::Vector2d d = p - box.centre.head<2>();
  const double lx = c * d.x() + s * d.y();
  const double ly = -s * d.x() + c * d.y();
  const double ex = std::max(0.0, std::abs(lx) - box.half_size.x());
  const double ey = std::max(0.0, std::abs(ly) - box.half_size.y());
  return std::hypot(ex, ey);
}

bool SpansHeight(const Box& box, double z_lo, double z_hi) {
  return box.centre.z() - box.half_size.z() <= z_hi && box.centre.z() + box.half_size.z() >= z_lo;
}

}  // namespace evermap::sim::world
