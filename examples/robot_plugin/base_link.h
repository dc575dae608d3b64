// The wire to the base: the three things a navigator needs from it. The
// robot interface (my_base_robot.h) does the MRPT side (command types,
// clamping, frames, timestamps); a link only talks to the hardware.
// SerialLink (serial_link.h) is where your base's protocol goes;
// LoopbackLink (loopback_link.h) stands in for a base, to try the plugin
// without hardware.
#pragma once

#include <mrpt/core/Clock.h>
#include <vector>

namespace my_robot_base {

struct Odometry {
  double x_m = 0, y_m = 0, yaw_rad = 0;  // odometry frame: x forward, y left, yaw counter-clockwise
  double v_mps = 0, w_rad_s = 0;         // current speeds
  mrpt::Clock::time_point stamp{};       // when the base measured it, on mrpt::Clock
};

struct ObstaclePoint {
  double x_m = 0, y_m = 0;  // robot frame: x forward, y left
};

class BaseLink {
 public:
  virtual ~BaseLink() = default;
  // The latest odometry the base reported; false if there is none (link down).
  virtual bool ReadOdometry(Odometry& odometry) = 0;
  // Speed command, already clamped to the base's limits; false if not sent.
  virtual bool SendVelocity(double v_mps, double w_rad_s) = 0;
  // The latest range readings as points; false if the sensors failed.
  virtual bool ReadObstacles(std::vector<ObstaclePoint>& points) = 0;
};

}  // namespace my_robot_base
