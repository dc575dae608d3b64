// The simulated diff-drive robot: MRPT's CVehicleSimul_DiffDriven for the
// true kinematics (first-order velocity response), evermap's odometry error
// model for what the wheel encoders report, and collision detection against
// the world's footprint. A collision stops the robot where it was before the
// colliding step and is reported.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "evermap/sim/footprint.h"
#include "evermap/sim/odometry_noise.h"
#include "evermap/sim/rig_options.h"

namespace evermap::sim {

struct Collision {
  double time_s = 0.0;     // simulated time of the step that collided
  Pose2 pose = Pose2::Zero();  // true pose where the robot stopped
  std::uint32_t object_id = 0;  // what it hit
};

class SimRobot {
 public:
  SimRobot(const RobotOptions& robot, const OdometryNoiseOptions& odometry, const Pose2& start,
           std::uint64_t seed);
  ~SimRobot();
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  // Commanded linear (m/s) and angular (rad/s) velocity, clamped to the limits.
  void Command(double v_mps, double w_rad_s);
  // Advances one step (RobotOptions::step_s). Returns the collision if the
  // step would have overlapped an obstacle; the robot then stays put with
  // zero velocity until commanded again.
  std::optional<Collision> Step(const std::vector<Obstacle2D>& obstacles);

  double time_s() const;          // simulated seconds since construction
  Pose2 true_pose() const;        // ground truth (never given to algorithms)
  Pose2 odometry_pose() const;    // integrated noisy increments, starts at `start`
  double speed_mps() const;       // current true linear velocity
  double turn_rate_rad_s() const; // current true angular velocity
  double distance_m() const;      // true distance driven
  const RobotOptions& options() const { return options_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RobotOptions options_;
};

}  // namespace evermap::sim
