// The simulated robot behind MRPT's robot interface, so MRPT's navigators
// (and evermap's) drive it exactly as they would drive a real robot through
// mrpt::nav::CRobot2NavInterface. Time is MRPT's simulated clock: while the
// interface exists, mrpt::Clock runs in its Simulated mode and Step()
// advances it with the robot, so every mrpt::Clock::now() inside MRPT's
// navigators reads simulated time (the previous clock source is restored on
// destruction; the clock is process-wide, so keep one interface at a time).
// The caller alternates navigator steps with Step().
//
// What the interface reports is what a robot without external localisation
// knows: the pose is the (noisy) odometry, obstacles come from the sonar
// ring (and the laser when enabled). Ground truth stays with the simulator
// (true_pose(), for tests and experiment scoring).
#pragma once

#include <random>
#include <vector>

#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include "evermap/core/time.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/rig_options.h"
#include "evermap/sim/robot.h"

namespace evermap::sim {

class SimNavInterface : public mrpt::nav::CRobot2NavInterface {
 public:
  // Whether the interface drives MRPT's process-wide clock (above). kOwn
  // leaves it alone: the interface's own timestamps still run on simulated
  // time, so several robots can run in parallel threads as long as nothing
  // in their control loop reads mrpt::Clock::now() (evermap's navigator and
  // its paper strategy do not; MRPT's reactive navigators do).
  enum class ClockUse { kDriveMrptClock, kOwn };

  // `start` is the wall-clock time of simulated t = 0. Both references must
  // outlive the interface.
  SimNavInterface(SimRobot& robot, Environment& environment, const RigOptions& rig, Ticks start,
                  std::uint64_t seed, ClockUse clock = ClockUse::kDriveMrptClock);
  ~SimNavInterface() override;
  SimNavInterface(const SimNavInterface&) = delete;
  SimNavInterface& operator=(const SimNavInterface&) = delete;

  // Advances the robot one simulation step; a collision stops it and is
  // recorded (returned and kept in collisions()).
  std::optional<Collision> Step();
  const std::vector<Collision>& collisions() const { return collisions_; }
  Ticks now() const;
  Pose2 true_pose() const { return robot_.true_pose(); }

  // mrpt::nav::CRobot2NavInterface
  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                               mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                               std::string& frame_id) override;
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& command) override;
  bool stop(bool is_emergency_stop = true) override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override;
  bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) override;
  double getNavigationTime() override;
  void resetNavigationTimer() override;
  // The simulated base has no watchdog (a command holds until the next one);
  // MRPT's defaults would only log that they do nothing.
  bool startWatchdog(float period_ms) override;
  bool stopWatchdog() override;

 private:
  SimRobot& robot_;
  Environment& environment_;
  RigOptions rig_;
  Ticks start_;
  std::mt19937_64 rng_;
  double navigation_start_s_ = 0.0;
  std::vector<Collision> collisions_;
  ClockUse clock_;
  mrpt::Clock::Source previous_clock_;
};

}  // namespace evermap::sim
