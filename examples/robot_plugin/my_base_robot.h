// The base behind MRPT's robot interface, as evermap's navigator drives it
// (the contract: evermap/navigation/robot_plugin_abi.h). Everything here is
// plumbing that any differential-drive base needs; the hardware is behind
// BaseLink (base_link.h).
#pragma once

#include <memory>

#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include "base_link.h"
#include "base_options.h"

namespace my_robot_base {

class MyBaseRobot final : public mrpt::nav::CRobot2NavInterface {
 public:
  MyBaseRobot(BaseOptions options, std::unique_ptr<BaseLink> link);
  ~MyBaseRobot() override;  // stops the base

  // Odometry pose in `pose` and `odometry`, speeds in the odometry frame,
  // the reading's mrpt::Clock stamp.
  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                               mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                               std::string& frame_id) override;
  // Only CVehicleVelCmd_DiffDriven; clamped to max_speed_mps / max_turn_rate_rad_s.
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& command) override;
  bool stop(bool is_emergency_stop = true) override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override;
  // Points in the robot frame.
  bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) override;
  // The base stops by itself (command_timeout_s); MRPT's watchdog calls are accepted.
  bool startWatchdog(float period_ms) override;
  bool stopWatchdog() override;

 private:
  BaseOptions options_;
  std::unique_ptr<BaseLink> link_;
};

}  // namespace my_robot_base
