#include "loopback_link.h"

#include <algorithm>
#include <cmath>

namespace my_robot_base {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

LoopbackLink::LoopbackLink(double command_timeout_s) : command_timeout_s_(command_timeout_s) {
  state_.stamp = mrpt::Clock::now();
  last_command_ = state_.stamp;
}

void LoopbackLink::AdvanceTo(mrpt::Clock::time_point now) {
  double dt = mrpt::Clock::toDouble(now) - mrpt::Clock::toDouble(state_.stamp);
  if (dt <= 0) return;
  // The base's own watchdog: a command holds for command_timeout_s at most.
  const double held = mrpt::Clock::toDouble(last_command_) + command_timeout_s_ - mrpt::Clock::toDouble(state_.stamp);
  const double moving = std::clamp(held, 0.0, dt);
  const double yaw0 = state_.yaw_rad;
  if (std::abs(state_.w_rad_s) < 1e-9) {
    state_.x_m += state_.v_mps * moving * std::cos(yaw0);
    state_.y_m += state_.v_mps * moving * std::sin(yaw0);
  } else {
    const double yaw1 = yaw0 + state_.w_rad_s * moving;
    const double r = state_.v_mps / state_.w_rad_s;
    state_.x_m += r * (std::sin(yaw1) - std::sin(yaw0));
    state_.y_m -= r * (std::cos(yaw1) - std::cos(yaw0));
    state_.yaw_rad = std::remainder(yaw1, 2 * kPi);
  }
  if (moving < dt) state_.v_mps = state_.w_rad_s = 0;
  state_.stamp = now;
}

bool LoopbackLink::ReadOdometry(Odometry& odometry) {
  AdvanceTo(mrpt::Clock::now());
  odometry = state_;
  return true;
}

bool LoopbackLink::SendVelocity(double v_mps, double w_rad_s) {
  const auto now = mrpt::Clock::now();
  AdvanceTo(now);
  state_.v_mps = v_mps;
  state_.w_rad_s = w_rad_s;
  last_command_ = now;
  return true;
}

bool LoopbackLink::ReadObstacles(std::vector<ObstaclePoint>& points) {
  points.clear();
  return true;
}

}  // namespace my_robot_base
