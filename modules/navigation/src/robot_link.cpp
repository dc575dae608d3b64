#include "robot_link.h"

#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>

namespace evermap::navigation::internal {

RobotLink::RobotLink(mrpt::nav::CRobot2NavInterface* robot) : robot_(robot) {
  logging_enable_console_output = false;
  setMinLoggingLevel(mrpt::system::LVL_ERROR);
}

bool RobotLink::getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                                        mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                                        std::string& frame_id) {
  return robot_ && robot_->getCurrentPoseAndSpeeds(pose, velocity_global, timestamp, odometry, frame_id);
}

bool RobotLink::changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& command) {
  return robot_ && robot_->changeSpeeds(command);
}

bool RobotLink::changeSpeedsNOP() { return robot_ && robot_->changeSpeedsNOP(); }

bool RobotLink::stop(bool is_emergency_stop) { return robot_ && robot_->stop(is_emergency_stop); }

mrpt::kinematics::CVehicleVelCmd::Ptr RobotLink::getEmergencyStopCmd() {
  if (robot_) return robot_->getEmergencyStopCmd();
  return getStopCmd();
}

mrpt::kinematics::CVehicleVelCmd::Ptr RobotLink::getStopCmd() {
  if (robot_) return robot_->getStopCmd();
  auto cmd = std::make_shared<mrpt::kinematics::CVehicleVelCmd_DiffDriven>();
  cmd->setToStop();
  return cmd;
}

mrpt::kinematics::CVehicleVelCmd::Ptr RobotLink::getAlignCmd(double relative_heading_radians) {
  return robot_ ? robot_->getAlignCmd(relative_heading_radians) : nullptr;
}

bool RobotLink::startWatchdog(float period_ms) { return !robot_ || robot_->startWatchdog(period_ms); }
bool RobotLink::stopWatchdog() { return !robot_ || robot_->stopWatchdog(); }

bool RobotLink::senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) {
  return robot_ && robot_->senseObstacles(obstacles, timestamp);
}

double RobotLink::getNavigationTime() { return robot_ ? robot_->getNavigationTime() : 0.0; }

void RobotLink::resetNavigationTimer() {
  if (robot_) robot_->resetNavigationTimer();
}

}  // namespace evermap::navigation::internal
