// The robot as PtgAvoidance's MRPT navigator sees it: a CRobot2NavInterface
// that forwards every robot call to the real interface, so the navigator's
// own chatter stays out of the robot's logger (the base class prints an INFO
// line for every event it does not handle) and the events the navigator
// raises are counted. Without a robot (nullptr) it is a robot that refuses
// everything, for loading a configuration into a throwaway navigator.
#pragma once

#include <mrpt/nav/reactive/CRobot2NavInterface.h>

namespace evermap::navigation::internal {

class RobotLink : public mrpt::nav::CRobot2NavInterface {
 public:
  explicit RobotLink(mrpt::nav::CRobot2NavInterface* robot);

  mrpt::nav::CRobot2NavInterface* robot() const { return robot_; }
  // How often the navigator reported that every PTG starts in collision.
  int apparent_collisions() const { return apparent_collisions_; }
  int way_seems_blocked() const { return way_seems_blocked_; }

  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                               mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                               std::string& frame_id) override;
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& command) override;
  bool changeSpeedsNOP() override;
  bool stop(bool is_emergency_stop = true) override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getAlignCmd(double relative_heading_radians) override;
  bool startWatchdog(float period_ms) override;
  bool stopWatchdog() override;
  bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) override;
  double getNavigationTime() override;
  void resetNavigationTimer() override;

  // Events: counted, otherwise ignored (PtgAvoidance reports through its
  // step results).
  void sendNavigationStartEvent() override {}
  void sendNavigationEndEvent() override {}
  void sendWaypointReachedEvent(int, bool) override {}
  void sendNewWaypointTargetEvent(int) override {}
  void sendNavigationEndDueToErrorEvent() override {}
  void sendWaySeemsBlockedEvent() override { ++way_seems_blocked_; }
  void sendApparentCollisionEvent() override { ++apparent_collisions_; }
  void sendCannotGetCloserToBlockedTargetEvent() override {}

 private:
  mrpt::nav::CRobot2NavInterface* robot_;
  int apparent_collisions_ = 0;
  int way_seems_blocked_ = 0;
};

}  // namespace evermap::navigation::internal
