// The world as the robot's sensors meet it over time: the Scene of the
// World at a time, its Renderer and its collision footprint, rebuilt when
// simulated time has moved on by `refresh_s` (people and objects change on a
// scale of minutes; rebuilding every sensor frame would be wasted work).
#pragma once

#include <memory>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/sim/footprint.h"
#include "evermap/sim/renderer.h"
#include "evermap/sim/world.h"

namespace evermap::sim {

class Environment {
 public:
  Environment(const World& world, double robot_height_m, double refresh_s = 1.0);

  const World& world() const { return world_; }
  // The renderer / footprint valid at t (rebuilt if t is refresh_s or more
  // away from the time they were built for).
  const Renderer& RendererAt(Ticks t);
  const std::vector<Obstacle2D>& ObstaclesAt(Ticks t);

 private:
  void Refresh(Ticks t);

  const World& world_;
  double robot_height_m_;
  Ticks refresh_ticks_;
  Ticks built_at_ = 0;
  std::unique_ptr<Renderer> renderer_;
  std::vector<Obstacle2D> obstacles_;
};

// Camera pose in the world for a robot at `pose` with a sensor mounted at
// (x, 0, z) of the body frame, looking along the body +x axis.
Eigen::Isometry3d MountPose(const Eigen::Vector3d& robot_pose, double mount_x_m, double mount_z_m);

}  // namespace evermap::sim
