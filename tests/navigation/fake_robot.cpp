#include "fake_robot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

#include <mrpt/core/Clock.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/math/TTwist2D.h>

#include "evermap/core/angles.h"

namespace evermap::testing {

SonarRing SonarRing::Pioneer() {
  static constexpr std::array<double, 16> kYawDeg = {90,  50,   30,   10,   -10, -30, -50, -90,
                                                     -90, -130, -150, -170, 170, 150, 130, 90};
  SonarRing ring;
  for (size_t i = 0; i < kYawDeg.size(); ++i) {
    const double yaw = DegToRad(kYawDeg[i]);
    const double shift = i < 8 ? 0.05 : -0.05;
    ring.mounts.push_back({0.2 * std::cos(yaw) + shift, 0.2 * std::sin(yaw), yaw});
  }
  return ring;
}

FakeRobot::FakeRobot(double x, double y, double yaw_rad, double start_s)
    : start_s_(start_s), x_(x), y_(y), yaw_(WrapToPi(yaw_rad)) {
  min_clearance_m_ = WorldClearance();
}

void FakeRobot::SetPose(double x, double y, double yaw_rad) {
  x_ = x;
  y_ = y;
  yaw_ = WrapToPi(yaw_rad);
}

void FakeRobot::SetSpeedLimits(double max_v_mps, double max_w_rad_s) {
  max_v_ = max_v_mps;
  max_w_ = max_w_rad_s;
}

mrpt::system::TTimeStamp FakeRobot::Stamp() const { return mrpt::Clock::fromDouble(start_s_ + t_s_); }
double FakeRobot::clock_s() const { return mrpt::Clock::toDouble(Stamp()); }

void FakeRobot::Integrate(double dt) {
  const double dyaw = w_ * dt;
  if (std::abs(dyaw) < 1e-12) {
    x_ += v_ * dt * std::cos(yaw_);
    y_ += v_ * dt * std::sin(yaw_);
  } else {
    const double r = v_ / w_;
    x_ += r * (std::sin(yaw_ + dyaw) - std::sin(yaw_));
    y_ -= r * (std::cos(yaw_ + dyaw) - std::cos(yaw_));
  }
  yaw_ = WrapToPi(yaw_ + dyaw);
}

void FakeRobot::Advance(double dt_s) {
  if (!(dt_s >= 0.0)) return;
  // Sub-steps only for the clearance bookkeeping: the arcs are exact anyway.
  const double pieces = std::max({1.0, std::ceil(std::abs(v_) * dt_s / 0.005),
                                  std::ceil(std::abs(w_) * dt_s / DegToRad(1.0))});
  const int n = static_cast<int>(std::min(pieces, 1e6));
  for (int i = 0; i < n; ++i) {
    Integrate(dt_s / n);
    min_clearance_m_ = std::min(min_clearance_m_, WorldClearance());
  }
  t_s_ += dt_s;
}

void FakeRobot::SetWorldPoints(std::vector<FakePoint> points) {
  world_points_ = std::move(points);
  min_clearance_m_ = WorldClearance();
}

double FakeRobot::WorldClearance() const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const FakePoint& p : world_points_) nearest = std::min(nearest, std::hypot(p.x - x_, p.y - y_));
  return nearest;
}

std::vector<FakePoint> FakeRobot::SensedPoints() const {
  std::vector<FakePoint> points = robot_points_;
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  for (const FakePoint& p : world_points_) {
    const double dx = p.x - x_, dy = p.y - y_;
    points.push_back({c * dx + s * dy, -s * dx + c * dy});
  }
  if (!ring_) return points;
  std::vector<FakePoint> readings;
  for (const SonarRing::Mount& m : ring_->mounts) {
    double nearest = ring_->max_range_m;
    for (const FakePoint& p : points) {
      const double dx = p.x - m.x, dy = p.y - m.y;
      const double range = std::hypot(dx, dy);
      if (std::abs(WrapToPi(std::atan2(dy, dx) - m.yaw_rad)) <= ring_->cone_half_angle_rad)
        nearest = std::min(nearest, range);
    }
    if (nearest < ring_->max_range_m)
      readings.push_back({m.x + nearest * std::cos(m.yaw_rad), m.y + nearest * std::sin(m.yaw_rad)});
  }
  return readings;
}

bool FakeRobot::getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                                        mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                                        std::string& frame_id) {
  if (refuse_.pose) return false;
  pose = mrpt::math::TPose2D(x_, y_, yaw_);
  odometry = pose;
  velocity_global = mrpt::math::TTwist2D(v_ * std::cos(yaw_), v_ * std::sin(yaw_), w_);
  timestamp = Stamp();
  frame_id = "map";
  return true;
}

bool FakeRobot::changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& command) {
  if (refuse_.commands) return false;
  const auto* diff = dynamic_cast<const mrpt::kinematics::CVehicleVelCmd_DiffDriven*>(&command);
  if (!diff) return false;
  v_ = std::clamp(diff->lin_vel, -max_v_, max_v_);
  w_ = std::clamp(diff->ang_vel, -max_w_, max_w_);
  commands_.push_back({t_s_, v_, w_, false});
  return true;
}

bool FakeRobot::stop(bool /*is_emergency_stop*/) {
  if (refuse_.stop) return false;
  v_ = 0.0;
  w_ = 0.0;
  commands_.push_back({t_s_, 0.0, 0.0, true});
  return true;
}

mrpt::kinematics::CVehicleVelCmd::Ptr FakeRobot::getEmergencyStopCmd() { return getStopCmd(); }

mrpt::kinematics::CVehicleVelCmd::Ptr FakeRobot::getStopCmd() {
  auto cmd = std::make_shared<mrpt::kinematics::CVehicleVelCmd_DiffDriven>();
  cmd->setToStop();
  return cmd;
}

bool FakeRobot::senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) {
  if (refuse_.sensing) return false;
  ++sense_calls_;
  obstacles.clear();
  for (const FakePoint& p : SensedPoints())
    obstacles.insertPoint(static_cast<float>(p.x), static_cast<float>(p.y), 0.0f);
  timestamp = Stamp();
  return true;
}

}  // namespace evermap::testing
