// A scripted robot behind MRPT's robot interface, for tests of anything that
// drives an mrpt::nav::CRobot2NavInterface (the drive strategies, the route
// navigator) without the simulator.
//
// Motion: perfect unicycle kinematics. The last accepted command (v, w)
// holds until the next one and is integrated exactly (circular arcs) when
// the test calls Advance(dt); nothing moves between Advance calls. Optional
// speed limits clamp commands (default: none).
//
// Time: the robot keeps its own simulated time t (seconds since
// construction, advanced only by Advance) and reports timestamps
// mrpt::Clock::fromDouble(start_s + t). The global MRPT clock is never
// touched, so several fakes (and the simulator) can coexist. clock_s() is
// exactly what a strategy reads back with mrpt::Clock::toDouble(), i.e. the
// value to put in DriveGoal::heading_stamp_s for "a panorama taken now".
//
// Pose: the reported pose and odometry are the true pose (no noise), frame
// "map".
//
// Obstacles, both kinds may be combined:
//  - SetRobotFramePoints: a fixed list in the robot frame (x forward, y
//    left), reported as is whatever the robot does (a scripted sonar reading);
//  - SetWorldPoints: world-frame points, transformed by the current pose at
//    every senseObstacles (closed-loop tests).
// By default every point is reported (no range limit, no occlusion). With
// SetSonarRing, the points are seen through a sonar ring instead: each
// sonar reports its nearest point within its cone and range, placed on the
// sonar's axis at that range (as the simulator's ring does), and nothing
// when none; SonarRing::Pioneer() is the simulator's 16-sonar ring.
//
// Bookkeeping: every changeSpeeds / stop is recorded with its time
// (commands()); min_world_clearance_m() is the smallest distance between
// the robot centre and any world point over every pose Advance passed
// through (sub-steps of at most 5 mm and 1 deg).
//
// Failures: Refuse(...) makes the chosen calls return false (and do nothing).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <mrpt/nav/reactive/CRobot2NavInterface.h>

namespace evermap::testing {

struct FakePoint {
  double x = 0.0, y = 0.0;
};

struct FakeCommand {
  double t_s = 0.0;  // robot time when it was given
  double v_mps = 0.0;
  double w_rad_s = 0.0;
  bool stop = false;  // came through stop() (v = w = 0)
};

// A ring of sonars in the robot frame.
struct SonarRing {
  struct Mount {
    double x = 0.0, y = 0.0, yaw_rad = 0.0;
  };
  std::vector<Mount> mounts;
  double cone_half_angle_rad = 0.2617993877991494;  // 15 deg (30 deg aperture)
  double max_range_m = 5.0;  // readings at or beyond are dropped
  // The simulator's Pioneer ring (sim/range_sensors.cpp): front sonars at
  // 90, 50, 30, 10, -10, -30, -50, -90 deg, rear at -90, -130, -150, -170,
  // 170, 150, 130, 90 deg, on a 0.2 m ring shifted 0.05 m forward (front
  // half) or backward (rear half); 30 deg cones, 5 m range.
  static SonarRing Pioneer();
};

class FakeRobot : public mrpt::nav::CRobot2NavInterface {
 public:
  // Any fixed epoch works; this one is 2027-01-15 08:00 UTC.
  static constexpr double kDefaultStartS = 1'800'000'000.0;

  explicit FakeRobot(double x = 0.0, double y = 0.0, double yaw_rad = 0.0, double start_s = kDefaultStartS);

  // Integrates the current command over dt_s >= 0 and advances the time.
  void Advance(double dt_s);

  double time_s() const { return t_s_; }
  double clock_s() const;  // mrpt::Clock::toDouble of the current timestamp
  double x() const { return x_; }
  double y() const { return y_; }
  double yaw() const { return yaw_; }  // radians, wrapped to [-pi, pi)
  double v_mps() const { return v_; }  // the command in effect
  double w_rad_s() const { return w_; }
  void SetPose(double x, double y, double yaw_rad);
  void SetSpeedLimits(double max_v_mps, double max_w_rad_s);

  void SetRobotFramePoints(std::vector<FakePoint> points) { robot_points_ = std::move(points); }
  // Also restarts min_world_clearance_m() at the current pose.
  void SetWorldPoints(std::vector<FakePoint> points);
  void SetSonarRing(std::optional<SonarRing> ring) { ring_ = std::move(ring); }
  // What senseObstacles reports at the current pose.
  std::vector<FakePoint> SensedPoints() const;
  // +inf without world points.
  double min_world_clearance_m() const { return min_clearance_m_; }
  // Distance from the robot centre to the nearest world point now.
  double WorldClearance() const;

  struct Refusals {
    bool pose = false, commands = false, stop = false, sensing = false;
  };
  void Refuse(Refusals refusals) { refuse_ = refusals; }

  const std::vector<FakeCommand>& commands() const { return commands_; }
  int sense_calls() const { return sense_calls_; }

  // mrpt::nav::CRobot2NavInterface
  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                               mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                               std::string& frame_id) override;
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& command) override;
  bool stop(bool is_emergency_stop = true) override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override;
  mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override;
  bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) override;
  double getNavigationTime() override { return t_s_ - navigation_start_s_; }
  void resetNavigationTimer() override { navigation_start_s_ = t_s_; }

 private:
  mrpt::system::TTimeStamp Stamp() const;
  void Integrate(double dt_s);

  double start_s_;
  double t_s_ = 0.0;
  double navigation_start_s_ = 0.0;
  double x_, y_, yaw_;
  double v_ = 0.0, w_ = 0.0;
  double max_v_ = std::numeric_limits<double>::infinity();
  double max_w_ = std::numeric_limits<double>::infinity();
  std::vector<FakePoint> robot_points_, world_points_;
  std::optional<SonarRing> ring_;
  double min_clearance_m_ = std::numeric_limits<double>::infinity();
  Refusals refuse_;
  std::vector<FakeCommand> commands_;
  int sense_calls_ = 0;
};

}  // namespace evermap::testing
