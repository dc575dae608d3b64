// A ground-truth path follower for the simulator's scripted drivers: pure
// pursuit (Coulter 1992) along a closed polyline, the route loop. It steers
// towards the point `lookahead_m` ahead of the robot's projection on the
// loop and finishes after one full lap. It reads the true pose, so it is a
// scenario driver, never part of evermap's navigation.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "evermap/sim/odometry_noise.h"

namespace evermap::sim {

class RouteFollower {
 public:
  // `loop`: at least 2 distinct vertices; the last connects back to the first.
  RouteFollower(std::vector<Eigen::Vector2d> loop, double lookahead_m);

  // (v, w) for the robot at `pose`. `lateral_offset_m` shifts the pursued
  // point sideways (a human operator's imperfect line). Updates progress.
  Eigen::Vector2d Control(const Pose2& pose, double speed_mps, double max_turn_rate_rad_s,
                          double lateral_offset_m = 0.0);

  bool done() const { return progress_m_ >= length_m_ - 0.05; }
  double progress_m() const { return progress_m_; }
  double length_m() const { return length_m_; }
  // Point and unit tangent of the loop at arc length s (any s; wraps).
  Eigen::Vector2d PointAt(double s) const;
  Eigen::Vector2d TangentAt(double s) const;
  // The pose at the start of the loop: first vertex, facing the second.
  Pose2 StartPose() const;

 private:
  size_t SegmentAt(double s) const;

  std::vector<Eigen::Vector2d> loop_;
  std::vector<double> cumulative_;  // arc length at each vertex; back() = length
  double length_m_ = 0.0;
  double lookahead_m_;
  double progress_m_ = 0.0;  // unwrapped arc length of the robot's projection
};

}  // namespace evermap::sim
