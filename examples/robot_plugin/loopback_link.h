// A base that is not there: commands are integrated into the odometry
// (unicycle model, on mrpt::Clock), no obstacles are ever seen. Lets you run
// `evermap navigate --live ... --robot-plugin libmy_robot_base.so` with
// link = loopback to check the plugin's plumbing before it drives anything.
// Like a real base it stops by itself when no command came for
// command_timeout_s.
#pragma once

#include "base_link.h"

namespace my_robot_base {

class LoopbackLink final : public BaseLink {
 public:
  explicit LoopbackLink(double command_timeout_s);
  bool ReadOdometry(Odometry& odometry) override;
  bool SendVelocity(double v_mps, double w_rad_s) override;
  bool ReadObstacles(std::vector<ObstaclePoint>& points) override;

 private:
  void AdvanceTo(mrpt::Clock::time_point now);

  double command_timeout_s_;
  Odometry state_;
  mrpt::Clock::time_point last_command_{};
};

}  // namespace my_robot_base
