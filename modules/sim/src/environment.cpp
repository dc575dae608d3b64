#include "evermap/sim/environment.h"

#include <cstdlib>

namespace evermap::sim {

Environment::Environment(const World& world, double robot_height_m, double refresh_s)
    : world_(world), robot_height_m_(robot_height_m), refresh_ticks_(SecondsToTicks(refresh_s)) {}

void Environment::Refresh(Ticks t) {
  if (renderer_ && std::llabs(t - built_at_) < refresh_ticks_) return;
  const Scene scene = world_.SceneAt(t);
  renderer_ = std::make_unique<Renderer>(scene);
  // The floor (top at z = 0) must not count; 2 cm clears carpet-thin boxes.
  obstacles_ = Footprint(scene, 0.02, robot_height_m_);
  built_at_ = t;
}

const Renderer& Environment::RendererAt(Ticks t) {
  Refresh(t);
  return *renderer_;
}

const std::vector<Obstacle2D>& Environment::ObstaclesAt(Ticks t) {
  Refresh(t);
  return obstacles_;
}

Eigen::Isometry3d MountPose(const Eigen::Vector3d& robot_pose, double mount_x_m, double mount_z_m) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(robot_pose.z(), Eigen::Vector3d::UnitZ()));
  const double c = std::cos(robot_pose.z()), s = std::sin(robot_pose.z());
  pose.translation() = Eigen::Vector3d(robot_pose.x() + c * mount_x_m, robot_pose.y() + s * mount_x_m, mount_z_m);
  return pose;
}

}  // namespace evermap::sim
