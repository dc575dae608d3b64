// The scripted robot the navigation tests drive (fake_robot.h): exact arcs,
// its own clock, both kinds of scripted obstacles and the sonar ring.
#include "fake_robot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <mrpt/core/Clock.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/math/TTwist2D.h>

#include "evermap/core/angles.h"

namespace evermap::testing {
namespace {

bool Drive(FakeRobot& robot, double v, double w) {
  mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
  cmd.lin_vel = v;
  cmd.ang_vel = w;
  return robot.changeSpeeds(cmd);
}

TEST(FakeRobot, IntegratesExactArcsOnItsOwnClock) {
  FakeRobot robot(1.0, 2.0, 0.0);
  const auto global_clock = mrpt::Clock::getActiveClock();
  ASSERT_TRUE(Drive(robot, 0.5, 0.25));  // radius 2 m, counter-clockwise
  // A quarter circle in 10 coarse steps lands exactly where the arc ends.
  for (int i = 0; i < 10; ++i) robot.Advance(std::numbers::pi / 0.25 / 2 / 10);
  EXPECT_NEAR(robot.x(), 3.0, 1e-9);
  EXPECT_NEAR(robot.y(), 4.0, 1e-9);
  EXPECT_NEAR(robot.yaw(), std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(robot.time_s(), 2 * std::numbers::pi, 1e-12);

  mrpt::math::TPose2D pose, odometry;
  mrpt::math::TTwist2D velocity;
  mrpt::system::TTimeStamp stamp;
  std::string frame;
  ASSERT_TRUE(robot.getCurrentPoseAndSpeeds(pose, velocity, stamp, odometry, frame));
  EXPECT_EQ(pose.x, robot.x());
  EXPECT_EQ(odometry.phi, robot.yaw());
  EXPECT_NEAR(velocity.vy, 0.5, 1e-9);  // heading north
  EXPECT_EQ(mrpt::Clock::toDouble(stamp), robot.clock_s());
  EXPECT_NEAR(robot.clock_s(), FakeRobot::kDefaultStartS + 2 * std::numbers::pi, 1e-5);
  EXPECT_EQ(mrpt::Clock::getActiveClock(), global_clock);

  ASSERT_TRUE(robot.stop(false));
  robot.Advance(1.0);
  EXPECT_NEAR(robot.y(), 4.0, 1e-9);
  ASSERT_EQ(robot.commands().size(), 2u);
  EXPECT_TRUE(robot.commands()[1].stop);
  EXPECT_NEAR(robot.commands()[1].t_s, 2 * std::numbers::pi, 1e-12);
}

TEST(FakeRobot, ReportsRobotFrameAndWorldPoints) {
  FakeRobot robot(1.0, 0.0, std::numbers::pi / 2);  // facing +y
  robot.SetRobotFramePoints({{0.5, 0.0}});
  robot.SetWorldPoints({{1.0, 2.0}, {0.0, 0.0}});
  mrpt::maps::CSimplePointsMap points;
  mrpt::system::TTimeStamp stamp;
  ASSERT_TRUE(robot.senseObstacles(points, stamp));
  ASSERT_EQ(points.size(), 3u);
  float x = 0, y = 0;
  points.getPoint(0, x, y);
  EXPECT_FLOAT_EQ(x, 0.5f);
  points.getPoint(1, x, y);  // 2 m ahead
  EXPECT_NEAR(x, 2.0, 1e-6);
  EXPECT_NEAR(y, 0.0, 1e-6);
  points.getPoint(2, x, y);  // west of a robot facing north: 1 m to its left
  EXPECT_NEAR(x, 0.0, 1e-6);
  EXPECT_NEAR(y, 1.0, 1e-6);
  EXPECT_NEAR(robot.min_world_clearance_m(), 1.0, 1e-12);
  ASSERT_TRUE(Drive(robot, 1.0, 0.0));
  robot.Advance(1.5);  // to (1, 1.5): 0.5 m short of the point ahead
  EXPECT_NEAR(robot.min_world_clearance_m(), 0.5, 1e-9);
  robot.Advance(1.0);  // through it: seen within a 5 mm sub-step
  EXPECT_LE(robot.min_world_clearance_m(), 0.0025 + 1e-9);
}

TEST(FakeRobot, TheSonarRingReportsTheNearestEchoOnEachAxis) {
  FakeRobot robot;
  robot.SetSonarRing(SonarRing::Pioneer());
  robot.SetRobotFramePoints({{1.25, 0.05}, {1.0, 0.0}, {0.0, 6.0}});  // the last is out of range
  const std::vector<FakePoint> seen = robot.SensedPoints();
  // The +-10 deg sonars (at 0.2 m on the ring, 0.05 m forward) see (1, 0);
  // +-30 deg reach neither point within their 15 deg half-cones.
  ASSERT_EQ(seen.size(), 2u);
  for (const FakePoint& p : seen) {
    EXPECT_NEAR(std::abs(std::atan2(p.y, p.x - 0.05)), DegToRad(10), 1e-9);
    const double mount_x = 0.05 + 0.2 * std::cos(DegToRad(10)), mount_y = 0.2 * std::sin(DegToRad(10));
    EXPECT_NEAR(std::hypot(p.x - mount_x, std::abs(p.y) - mount_y),
                std::hypot(1.0 - mount_x, mount_y), 1e-9);
  }
}

TEST(FakeRobot, RefusedCallsReturnFalseAndDoNothing) {
  FakeRobot robot;
  robot.Refuse({.pose = false, .commands = true, .stop = true, .sensing = true});
  EXPECT_FALSE(Drive(robot, 1.0, 0.0));
  EXPECT_FALSE(robot.stop());
  mrpt::maps::CSimplePointsMap points;
  mrpt::system::TTimeStamp stamp;
  EXPECT_FALSE(robot.senseObstacles(points, stamp));
  robot.Advance(1.0);
  EXPECT_EQ(robot.x(), 0.0);
  EXPECT_TRUE(robot.commands().empty());
}

}  // namespace
}  // namespace evermap::testing
