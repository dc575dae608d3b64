#include "my_base_robot.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>

namespace my_robot_base {

MyBaseRobot::MyBaseRobot(BaseOptions options, std::unique_ptr<BaseLink> link)
    : options_(std::move(options)), link_(std::move(link)) {
  // MRPT's base class logs to the console by default; evermap owns stdout.
  logging_enable_console_output = false;
}

MyBaseRobot::~MyBaseRobot() { link_->SendVelocity(0, 0); }

bool MyBaseRobot::getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                                          mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                                          std::string& frame_id) {
  Odometry o;
  if (!link_->ReadOdometry(o)) {
    std::cerr << "my_robot_base: no odometry from the base\n";
    return false;
  }
  pose = mrpt::math::TPose2D(o.x_m, o.y_m, o.yaw_rad);
  odometry = pose;
  velocity_global = mrpt::math::TTwist2D(o.v_mps * std::cos(o.yaw_rad), o.v_mps * std::sin(o.yaw_rad), o.w_rad_s);
  timestamp = o.stamp;
  frame_id = "odom";
  return true;
}

bool MyBaseRobot::changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& command) {
  const auto* diff = dynamic_cast<const mrpt::kinematics::CVehicleVelCmd_DiffDriven*>(&command);
  if (diff == nullptr) {
    std::cerr << "my_robot_base: not a differential-drive command (" << command.GetRuntimeClass()->className << ")\n";
    return false;
  }
  const double v = std::clamp(diff->lin_vel, -options_.max_speed_mps, options_.max_speed_mps);
  const double w = std::clamp(diff->ang_vel, -options_.max_turn_rate_rad_s, options_.max_turn_rate_rad_s);
  if (!link_->SendVelocity(v, w)) {
    std::cerr << "my_robot_base: the speed command was not sent\n";
    return false;
  }
  return true;
}

bool MyBaseRobot::stop(bool /*is_emergency_stop*/) {
  // TODO (your base): an emergency stop may have its own frame (brakes).
  return link_->SendVelocity(0, 0);
}

mrpt::kinematics::CVehicleVelCmd::Ptr MyBaseRobot::getEmergencyStopCmd() { return getStopCmd(); }

mrpt::kinematics::CVehicleVelCmd::Ptr MyBaseRobot::getStopCmd() {
  auto cmd = std::make_shared<mrpt::kinematics::CVehicleVelCmd_DiffDriven>();
  cmd->setToStop();
  return cmd;
}

bool MyBaseRobot::senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) {
  std::vector<ObstaclePoint> points;
  if (!link_->ReadObstacles(points)) {
    std::cerr << "my_robot_base: no range readings from the base\n";
    return false;
  }
  obstacles.clear();
  for (const ObstaclePoint& p : points) {
    obstacles.insertPoint(static_cast<float>(p.x_m), static_cast<float>(p.y_m), 0.0f);
  }
  timestamp = mrpt::Clock::now();
  return true;
}

bool MyBaseRobot::startWatchdog(float /*period_ms*/) { return true; }
bool MyBaseRobot::stopWatchdog() { return true; }

}  // namespace my_robot_base
