#include "evermap/sim/robot.h"

#include <algorithm>
#include <cmath>

#include <mrpt/kinematics/CVehicleSimul_DiffDriven.h>

namespace evermap::sim {

struct SimRobot::Impl {
  Impl(const OdometryNoiseOptions& odometry, std::uint64_t seed) : noise(odometry, seed) {}
  mrpt::kinematics::CVehicleSimul_DiffDriven vehicle;
  OdometryNoise noise;
  Pose2 odometry = Pose2::Zero();
  double distance_m = 0.0;
};

namespace {
Pose2 ToPose(const mrpt::math::TPose2D& p) { return {p.x, p.y, p.phi}; }
}  // namespace

SimRobot::SimRobot(const RobotOptions& robot, const OdometryNoiseOptions& odometry, const Pose2& start,
                   std::uint64_t seed)
    : impl_(std::make_unique<Impl>(odometry, seed)), options_(robot) {
  auto& v = impl_->vehicle;
  v.setDelayModelParams(options_.accel_time_constant_s, 0.0);
  // MRPT's own odometry errors draw from its global RNG; evermap adds its
  // seeded model instead.
  v.setOdometryErrors(false);
  v.resetTime();
  v.setCurrentGTPose({start.x(), start.y(), start.z()});
  impl_->odometry = start;
}

SimRobot::~SimRobot() = default;

void SimRobot::Command(double v_mps, double w_rad_s) {
  v_mps = std::clamp(v_mps, -options_.max_speed_mps, options_.max_speed_mps);
  w_rad_s = std::clamp(w_rad_s, -options_.max_turn_rate_rad_s, options_.max_turn_rate_rad_s);
  impl_->vehicle.movementCommand(v_mps, w_rad_s);
}

std::optional<Collision> SimRobot::Step(const std::vector<Obstacle2D>& obstacles) {
  auto& v = impl_->vehicle;
  const Pose2 before = true_pose();
  v.simulateOneTimeStep(options_.step_s);
  const Pose2 after = true_pose();
  if (auto hit = FirstOverlap(obstacles, after.head<2>(), options_.radius_m)) {
    // Undo the step and stop dead, as a bumper would: resetStatus() clears
    // every velocity and pending command (but not the clock).
    v.resetStatus();
    v.setCurrentGTPose({before.x(), before.y(), before.z()});
    return Collision{v.getTime(), before, hit->object_id};
  }
  const Pose2 increment = Between(before, after);
  impl_->odometry = Compose(impl_->odometry, impl_->noise.Corrupt(increment));
  impl_->distance_m += std::hypot(increment.x(), increment.y());
  return std::nullopt;
}

double SimRobot::time_s() const { return impl_->vehicle.getTime(); }
Pose2 SimRobot::true_pose() const { return ToPose(impl_->vehicle.getCurrentGTPose()); }
Pose2 SimRobot::odometry_pose() const { return impl_->odometry; }
double SimRobot::speed_mps() const { return impl_->vehicle.getV(); }
double SimRobot::turn_rate_rad_s() const { return impl_->vehicle.getW(); }
double SimRobot::distance_m() const { return impl_->distance_m; }

}  // namespace evermap::sim
