#include "evermap/sim/nav_interface.h"

#include <cmath>

#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>

#include "evermap/sim/range_sensors.h"
#include "observation_builder.h"

namespace evermap::sim {

SimNavInterface::SimNavInterface(SimRobot& robot, Environment& environment, const RigOptions& rig, Ticks start,
                                 std::uint64_t seed, ClockUse clock)
    : robot_(robot),
      environment_(environment),
      rig_(rig),
      start_(start),
      rng_(seed),
      clock_(clock),
      previous_clock_(mrpt::Clock::getActiveClock()) {
  if (clock_ != ClockUse::kDriveMrptClock) return;
  // Set the time before switching, as MRPT recommends.
  mrpt::Clock::setSimulatedTime(detail::ToTimePoint(now()));
  mrpt::Clock::setActiveClock(mrpt::Clock::Source::Simulated);
}

SimNavInterface::~SimNavInterface() {
  if (clock_ == ClockUse::kDriveMrptClock) mrpt::Clock::setActiveClock(previous_clock_);
}

Ticks SimNavInterface::now() const { return start_ + SecondsToTicks(robot_.time_s()); }

std::optional<Collision> SimNavInterface::Step() {
  auto collision = robot_.Step(environment_.ObstaclesAt(now()));
  if (clock_ == ClockUse::kDriveMrptClock) mrpt::Clock::setSimulatedTime(detail::ToTimePoint(now()));
  if (collision) collisions_.push_back(*collision);
  return collision;
}

bool SimNavInterface::getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                                              mrpt::system::TTimeStamp& timestamp,
                                              mrpt::math::TPose2D& odometry, std::string& frame_id) {
  const Pose2 odo = robot_.odometry_pose();
  pose = mrpt::math::TPose2D(odo.x(), odo.y(), odo.z());
  odometry = pose;
  const double v = robot_.speed_mps();
  velocity_global = mrpt::math::TTwist2D(v * std::cos(odo.z()), v * std::sin(odo.z()), robot_.turn_rate_rad_s());
  timestamp = detail::ToTimePoint(now());
  frame_id = "map";
  return true;
}

bool SimNavInterface::changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& command) {
  const auto* diff = dynamic_cast<const mrpt::kinematics::CVehicleVelCmd_DiffDriven*>(&command);
  if (!diff) return false;
  robot_.Command(diff->lin_vel, diff->ang_vel);
  return true;
}

bool SimNavInterface::stop(bool /*is_emergency_stop*/) {
  robot_.Command(0.0, 0.0);
  return true;
}

mrpt::kinematics::CVehicleVelCmd::Ptr SimNavInterface::getEmergencyStopCmd() { return getStopCmd(); }

mrpt::kinematics::CVehicleVelCmd::Ptr SimNavInterface::getStopCmd() {
  auto cmd = std::make_shared<mrpt::kinematics::CVehicleVelCmd_DiffDriven>();
  cmd->setToStop();
  return cmd;
}

bool SimNavInterface::senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) {
  // Points in the robot frame, as MRPT's reactive navigators expect.
  obstacles.clear();
  const Ticks t = now();
  const Renderer& renderer = environment_.RendererAt(t);
  const Pose2 pose = robot_.true_pose();  // where the sensors physically are
  const std::vector<SonarMount> ring = SonarRing(rig_.sonar);
  const std::vector<double> sonar = SenseSonar(renderer, pose, rig_.sonar, rng_);
  for (size_t i = 0; i < ring.size(); ++i) {
    if (sonar[i] >= rig_.sonar.max_range_m) continue;
    const Eigen::Vector3d& p = ring[i].position;
    obstacles.insertPoint(static_cast<float>(p.x() + sonar[i] * std::cos(ring[i].yaw)),
                          static_cast<float>(p.y() + sonar[i] * std::sin(ring[i].yaw)), 0.0f);
  }
  if (rig_.laser.enabled) {
    const std::vector<double> scan = SenseLaser(renderer, pose, rig_.laser, rng_);
    for (int i = 0; i < rig_.laser.rays; ++i) {
      if (!std::isfinite(scan[i])) continue;
      const double a = -0.5 * rig_.laser.fov_rad + rig_.laser.fov_rad * i / (rig_.laser.rays - 1);
      obstacles.insertPoint(static_cast<float>(rig_.laser.mount_x_m + scan[i] * std::cos(a)),
                            static_cast<float>(scan[i] * std::sin(a)), 0.0f);
    }
  }
  timestamp = detail::ToTimePoint(t);
  return true;
}

double SimNavInterface::getNavigationTime() { return robot_.time_s() - navigation_start_s_; }
void SimNavInterface::resetNavigationTimer() { navigation_start_s_ = robot_.time_s(); }

bool SimNavInterface::startWatchdog(float /*period_ms*/) { return true; }
bool SimNavInterface::stopWatchdog() { return true; }

}  // namespace evermap::sim
