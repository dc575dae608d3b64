// Robot kinematics, odometry noise statistics, collisions, route following.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "evermap/sim/footprint.h"
#include "evermap/sim/odometry_noise.h"
#include "evermap/sim/robot.h"
#include "evermap/sim/route_follower.h"

namespace evermap::sim {
namespace {

TEST(PoseAlgebra, ComposeAndBetweenAreInverse) {
  const Pose2 a(1.0, -2.0, 0.7), b(0.3, 0.4, -2.5);
  const Pose2 c = Compose(a, b);
  const Pose2 d = Between(a, c);
  EXPECT_NEAR(d.x(), b.x(), 1e-12);
  EXPECT_NEAR(d.y(), b.y(), 1e-12);
  EXPECT_NEAR(d.z(), b.z(), 1e-12);
}

// Driving straight for D metres in many small steps: the heading error's
// standard deviation is rot_std_per_sqrt_m * sqrt(D), the forward error's
// trans_std_per_sqrt_m * sqrt(D), whatever the step size.
TEST(OdometryNoise, AccumulatedErrorMatchesTheModel) {
  OdometryNoiseOptions o;
  o.trans_std_per_sqrt_m = 0.03;
  o.rot_std_per_sqrt_m = 0.02;
  o.trans_std_per_sqrt_rad = 0.0;
  o.rot_std_per_sqrt_rad = 0.0;
  OdometryNoise noise(o, 42);
  const double distance = 4.0;
  for (int steps : {10, 200}) {
    const int trials = 4000;
    double sum_yaw2 = 0, sum_fwd2 = 0;
    for (int k = 0; k < trials; ++k) {
      Pose2 odo = Pose2::Zero();
      double fwd_error = 0;
      for (int s = 0; s < steps; ++s) {
        const Pose2 inc = noise.Corrupt({distance / steps, 0.0, 0.0});
        fwd_error += inc.x() - distance / steps;
        odo = Compose(odo, inc);
      }
      sum_yaw2 += odo.z() * odo.z();
      sum_fwd2 += fwd_error * fwd_error;
    }
    const double yaw_std = std::sqrt(sum_yaw2 / trials), fwd_std = std::sqrt(sum_fwd2 / trials);
    // 4000 trials: the sample std is within ~2.2 % (1 sigma) of the truth.
    EXPECT_NEAR(yaw_std, 0.02 * std::sqrt(distance), 0.08 * 0.02 * std::sqrt(distance)) << steps;
    EXPECT_NEAR(fwd_std, 0.03 * std::sqrt(distance), 0.08 * 0.03 * std::sqrt(distance)) << steps;
  }
}

TEST(OdometryNoise, ZeroModelIsExact) {
  OdometryNoiseOptions o;
  o.trans_std_per_sqrt_m = o.trans_std_per_sqrt_rad = o.rot_std_per_sqrt_m = o.rot_std_per_sqrt_rad = 0;
  OdometryNoise noise(o, 1);
  const Pose2 inc(0.1, 0.02, 0.3);
  EXPECT_EQ(noise.Corrupt(inc), inc);
}

TEST(Footprint, DistanceToRotatedRectangle) {
  const Obstacle2D o{{2.0, 0.0}, {1.0, 0.5}, std::numbers::pi / 2, 7};
  // Rotated by 90 deg: extends +-0.5 in x and +-1 in y around (2, 0).
  EXPECT_NEAR(DistanceTo(o, {2.0, 1.5}), 0.5, 1e-12);
  EXPECT_NEAR(DistanceTo(o, {3.0, 0.0}), 0.5, 1e-12);
  EXPECT_EQ(DistanceTo(o, {2.2, 0.5}), 0.0);
  EXPECT_TRUE(FirstOverlap({o}, {3.0, 0.0}, 0.6).has_value());
  EXPECT_FALSE(FirstOverlap({o}, {3.0, 0.0}, 0.4).has_value());
}

TEST(SimRobot, DrivesStraightAtTheCommandedSpeed) {
  RobotOptions r;
  r.accel_time_constant_s = 0.0;
  SimRobot robot(r, OdometryNoiseOptions{}, {0, 0, 0}, 3);
  robot.Command(0.4, 0.0);
  for (int i = 0; i < 250; ++i) ASSERT_FALSE(robot.Step({}).has_value());  // 5 s
  // MRPT integrates in 0.5 ms firmware periods, so a step may run a period long.
  EXPECT_NEAR(robot.time_s(), 5.0, 0.1);
  EXPECT_NEAR(robot.true_pose().x(), 0.4 * robot.time_s(), 0.01);
  EXPECT_NEAR(robot.true_pose().y(), 0.0, 1e-9);
  EXPECT_NEAR(robot.distance_m(), robot.true_pose().x(), 1e-9);
  // Odometry drifts from the truth but stays close over 2 m.
  EXPECT_NE(robot.odometry_pose(), robot.true_pose());
  EXPECT_NEAR(robot.odometry_pose().x(), 2.0, 0.2);
}

TEST(SimRobot, CollisionStopsTheRobotAndIsReported) {
  RobotOptions r;
  r.accel_time_constant_s = 0.0;
  SimRobot robot(r, OdometryNoiseOptions{}, {0, 0, 0}, 3);
  const std::vector<Obstacle2D> wall = {{{2.0, 0.0}, {0.05, 3.0}, 0.0, 99}};
  robot.Command(0.5, 0.0);
  std::optional<Collision> hit;
  for (int i = 0; i < 500 && !hit; ++i) hit = robot.Step(wall);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->object_id, 99u);
  // Stopped with its disk just short of the wall face at x = 1.95.
  EXPECT_LE(hit->pose.x() + r.radius_m, 1.95 + 1e-9);
  EXPECT_GT(hit->pose.x() + r.radius_m, 1.95 - 0.5 * r.step_s);
  EXPECT_EQ(robot.speed_mps(), 0.0);
  const Pose2 stopped = robot.true_pose();
  for (int i = 0; i < 10; ++i) robot.Step(wall);
  EXPECT_EQ(robot.true_pose(), stopped);
}

TEST(RouteFollower, ClosesASquareLoopNearTheLine) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  RouteFollower follower(square, 0.5);
  EXPECT_NEAR(follower.length_m(), 14.0, 1e-12);
  RobotOptions r;
  SimRobot robot(r, OdometryNoiseOptions{}, follower.StartPose(), 5);
  double worst = 0.0;
  int steps = 0;
  while (!follower.done() && steps < 20000) {
    const Eigen::Vector2d cmd = follower.Control(robot.true_pose(), 0.4, r.max_turn_rate_rad_s);
    robot.Command(cmd.x(), cmd.y());
    robot.Step({});
    ++steps;
    // Distance to the square's outline.
    const Eigen::Vector2d p = robot.true_pose().head<2>();
    const double d = std::min({std::abs(p.y()), std::abs(p.y() - 3), std::abs(p.x()), std::abs(p.x() - 4)});
    worst = std::max(worst, d);
  }
  EXPECT_TRUE(follower.done());
  EXPECT_LT(steps, 20000);
  // Pure pursuit cuts corners by a fraction of the look-ahead distance.
  EXPECT_LT(worst, 0.3);
  EXPECT_NEAR(robot.true_pose().x(), 0.0, 0.3);
  EXPECT_NEAR(robot.true_pose().y(), 0.0, 0.3);
}

}  // namespace
}  // namespace evermap::sim
