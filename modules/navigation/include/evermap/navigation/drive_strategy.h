// How the robot moves towards the visual heading: one control step of a
// reactive drive on MRPT's robot interface (mrpt::nav::CRobot2NavInterface).
//
// The route follower (route_navigator.h) turns each panorama into a desired
// heading in the odometry frame and calls Step() at the control rate; the
// strategy senses obstacles through the interface (senseObstacles: points in
// the robot frame - the sonar ring, and the laser when there is one), decides
// and commands the robot (changeSpeeds / stop). Two strategies exist:
//   paper - Dayoub et al.'s sonar rules (paper_avoidance.h),
//   ptg   - MRPT's PTG-based CReactiveNavigationSystem (ptg_avoidance.h).
// Neither reads ground truth: the pose they see is the interface's, i.e. the
// robot's odometry.
#pragma once

#include <string_view>

namespace mrpt::nav {
class CRobot2NavInterface;
}

namespace evermap::navigation {

// What the route follower asks for in one control step.
struct DriveGoal {
  // Desired heading in the odometry frame (radians, counter-clockwise), as
  // last estimated from a panorama.
  double heading_rad = 0.0;
  // Time of the panorama the heading came from, in seconds on the robot's
  // clock: mrpt::Clock::toDouble() of the timestamps that
  // getCurrentPoseAndSpeeds() reports. A strategy that must "re-estimate the heading" after
  // a manoeuvre waits for a goal whose stamp is later than the manoeuvre's
  // end (and holds still meanwhile).
  double heading_stamp_s = 0.0;
  double speed_mps = 0.3;  // cruise speed; 0 = stand still
};

// What one step did, for the run's log and metrics.
struct DriveStepReport {
  bool manoeuvre_started = false;  // an avoidance manoeuvre began in this step
  bool avoiding = false;           // an avoidance manoeuvre is in progress
  bool waiting_for_heading = false;  // holding still for a fresh heading
  bool failed = false;               // the robot interface refused a call
  const char* event = "";            // short name of what began, e.g. "turn_blocked"
};

class DriveStrategy {
 public:
  virtual ~DriveStrategy() = default;
  // One control step: sense, decide, command.
  virtual DriveStepReport Step(mrpt::nav::CRobot2NavInterface& robot, const DriveGoal& goal) = 0;
  // Stop the robot and forget any manoeuvre in progress.
  virtual void Halt(mrpt::nav::CRobot2NavInterface& robot) = 0;
  virtual std::string_view name() const = 0;
};

}  // namespace evermap::navigation
