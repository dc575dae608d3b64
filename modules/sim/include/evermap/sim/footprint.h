// The 2D footprint of a Scene at the robot's height, for collision checks:
// every box that reaches into the height band [z_min, z_max] becomes an
// oriented rectangle on the floor.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "evermap/sim/scene.h"

namespace evermap::sim {

struct Obstacle2D {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();  // along the rectangle's own axes
  double yaw = 0.0;
  std::uint32_t object_id = 0;
};

std::vector<Obstacle2D> Footprint(const Scene& scene, double z_min, double z_max);

// Euclidean distance from p to the rectangle (0 inside it).
double DistanceTo(const Obstacle2D& obstacle, const Eigen::Vector2d& p);

// The first obstacle closer than `radius` to p (a disk of that radius at p
// overlaps it), if any.
std::optional<Obstacle2D> FirstOverlap(const std::vector<Obstacle2D>& obstacles,
                                       const Eigen::Vector2d& p, double radius);

}  // namespace evermap::sim
