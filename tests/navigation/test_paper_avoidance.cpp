// The paper's sonar avoidance rules (paper_avoidance.h), each branch on
// scripted sonar readings through the fake robot, and a closed loop past a
// wall with the simulator's sonar ring.
//
// Tolerances: a manoeuvre leg ends once the remainder is within
// turn_tolerance (0.5 deg) / move_tolerance (2 mm), and its last command
// never covers more than the remainder in one control interval, so on the
// fake's perfect kinematics a leg of A ends in [A - tolerance, A].
#include "evermap/navigation/paper_avoidance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "evermap/core/angles.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "error_messages.h"
#include "fake_robot.h"

namespace evermap::navigation {
namespace {

using testing::FakePoint;
using testing::FakeRobot;

constexpr double kDt = 0.05;  // control interval, 20 Hz
constexpr double kTurnTol = 0.5;  // deg, PaperAvoidanceOptions::turn_tolerance_rad
constexpr double kMoveTol = 0.002;  // m

DriveGoal Goal(double heading_deg, double stamp_s, double speed_mps = 0.3) {
  return DriveGoal{DegToRad(heading_deg), stamp_s, speed_mps};
}

double YawDeg(const FakeRobot& robot) { return RadToDeg(robot.yaw()); }

// Steps (control step, then kDt of motion) while the manoeuvre that the
// first step must start is running; returns the report of the step where it
// ended. Every step in between must continue it without starting another.
DriveStepReport RunManoeuvre(PaperAvoidance& strategy, FakeRobot& robot, const DriveGoal& goal,
                             const char* event) {
  DriveStepReport r = strategy.Step(robot, goal);
  EXPECT_TRUE(r.manoeuvre_started);
  EXPECT_STREQ(r.event, event);
  for (int i = 0; i < 2000 && r.avoiding; ++i) {
    robot.Advance(kDt);
    r = strategy.Step(robot, goal);
    if (r.avoiding) {
      EXPECT_FALSE(r.manoeuvre_started) << "step " << i;
    }
  }
  EXPECT_FALSE(r.avoiding) << "the manoeuvre did not end";
  return r;
}

TEST(PaperAvoidance, FreeRotationExecutesTheTurnInPlace) {
  FakeRobot robot;
  // A wall close on the left blocks turning left, not turning right.
  robot.SetRobotFramePoints({{0.0, 0.35}});
  PaperAvoidance strategy;
  EXPECT_EQ(strategy.name(), "paper");
  int rotating = 0;
  for (int i = 0; i < 200; ++i) {
    const double error_deg = RadToDeg(WrapToPi(DegToRad(-60) - robot.yaw()));
    const DriveStepReport r = strategy.Step(robot, Goal(-60, robot.clock_s()));
    EXPECT_FALSE(r.manoeuvre_started || r.avoiding || r.waiting_for_heading || r.failed);
    const testing::FakeCommand& c = robot.commands().back();
    if (std::abs(error_deg) > 20.0) {  // a command to rotate: in place, towards the heading
      EXPECT_EQ(c.v_mps, 0.0);
      EXPECT_LT(c.w_rad_s, 0.0);
      EXPECT_LE(std::abs(c.w_rad_s), DegToRad(45) + 1e-12);
      ++rotating;
    }
    robot.Advance(kDt);
  }
  EXPECT_GT(rotating, 10);
  EXPECT_NEAR(YawDeg(robot), -60.0, 0.1);
  EXPECT_STREQ(strategy.last_event(), "");
}

TEST(PaperAvoidance, TurnBlockedTurnsTenDegreesTheOtherWayMovesFiftyMillimetresThenWaits) {
  FakeRobot robot;
  robot.SetRobotFramePoints({{0.0, 0.35}});  // the 90 deg sonar: 0.35 m < side_clearance 0.45
  PaperAvoidance strategy;
  const DriveGoal goal = Goal(60, robot.clock_s());  // asked to turn left
  const DriveStepReport end = RunManoeuvre(strategy, robot, goal, "turn_blocked");
  EXPECT_TRUE(end.waiting_for_heading);
  // Turned right by 10 deg (never more), in place, then drove straight.
  EXPECT_LE(YawDeg(robot), -10.0 + kTurnTol + 1e-9);
  EXPECT_GE(YawDeg(robot), -10.0 - 1e-9);
  const double moved = std::hypot(robot.x(), robot.y());
  EXPECT_LE(moved, 0.05 + 1e-9);
  EXPECT_GE(moved, 0.05 - kMoveTol - 1e-9);
  EXPECT_NEAR(std::atan2(robot.y(), robot.x()), robot.yaw(), 1e-6);
  bool forward_seen = false;
  for (const testing::FakeCommand& c : robot.commands()) {
    if (c.stop) continue;
    if (c.v_mps != 0.0) {
      forward_seen = true;
      EXPECT_GT(c.v_mps, 0.0);
      EXPECT_EQ(c.w_rad_s, 0.0);
    } else {
      EXPECT_FALSE(forward_seen) << "turned after moving";
      EXPECT_LT(c.w_rad_s, 0.0);
    }
  }
  EXPECT_TRUE(forward_seen);

  // Holds still until a heading newer than the manoeuvre arrives.
  const double x = robot.x(), yaw = robot.yaw();
  for (int i = 0; i < 40; ++i) {
    robot.Advance(kDt);
    const DriveStepReport r = strategy.Step(robot, goal);
    EXPECT_TRUE(r.waiting_for_heading);
    EXPECT_FALSE(r.avoiding || r.manoeuvre_started);
    EXPECT_TRUE(robot.commands().back().stop);
  }
  robot.Advance(kDt);
  EXPECT_EQ(robot.x(), x);
  EXPECT_EQ(robot.yaw(), yaw);
  // The fresh heading still asks for a left turn into the blocked side: the
  // rule applies again (the paper's recursion).
  const DriveStepReport again = strategy.Step(robot, Goal(60, robot.clock_s()));
  EXPECT_TRUE(again.manoeuvre_started);
  EXPECT_STREQ(again.event, "turn_blocked");
}

TEST(PaperAvoidance, BothSidesBlockedBacksUpOneHundredMillimetresThenWaits) {
  FakeRobot robot;
  robot.SetRobotFramePoints({{0.0, 0.35}, {0.02, -0.4}});
  PaperAvoidance strategy;
  const DriveGoal goal = Goal(60, robot.clock_s());
  const DriveStepReport end = RunManoeuvre(strategy, robot, goal, "both_blocked");
  EXPECT_TRUE(end.waiting_for_heading);
  EXPECT_EQ(robot.yaw(), 0.0);
  EXPECT_EQ(robot.y(), 0.0);
  EXPECT_LE(robot.x(), -0.10 + kMoveTol + 1e-9);
  EXPECT_GE(robot.x(), -0.10 - 1e-9);
  for (const testing::FakeCommand& c : robot.commands()) {
    if (!c.stop) {
      EXPECT_LT(c.v_mps, 0.0);
    }
    EXPECT_EQ(c.w_rad_s, 0.0);
  }
  robot.Advance(kDt);
  EXPECT_TRUE(strategy.Step(robot, goal).waiting_for_heading);
  EXPECT_STREQ(strategy.last_event(), "both_blocked");
}

TEST(PaperAvoidance, BackingUpNeverDrivesIntoABlockedRear) {
  FakeRobot robot;
  robot.SetRobotFramePoints({{0.0, 0.35}, {0.0, -0.35}, {-0.3, 0.0}});  // rear 0.3 m < 0.40
  PaperAvoidance strategy;
  const DriveStepReport r = strategy.Step(robot, Goal(-90, robot.clock_s()));
  EXPECT_TRUE(r.manoeuvre_started);
  EXPECT_STREQ(r.event, "both_blocked");
  EXPECT_FALSE(r.avoiding);
  EXPECT_TRUE(r.waiting_for_heading);
  robot.Advance(kDt);
  EXPECT_EQ(robot.x(), 0.0);
  EXPECT_TRUE(robot.commands().back().stop);
}

// A front obstacle at world (0.5, y_front), another on one side at world
// (0, y_side); returns the robot after the forward-blocked manoeuvre ended.
FakeRobot ForwardBlocked(double y_front, double y_side, PaperAvoidance& strategy) {
  FakeRobot robot;
  robot.SetWorldPoints({{0.5, y_front}, {0.0, y_side}});
  const DriveStepReport end = RunManoeuvre(strategy, robot, Goal(0, robot.clock_s()), "forward_blocked");
  EXPECT_FALSE(end.waiting_for_heading);  // the paper re-estimates only after the other two
  return robot;
}

TEST(PaperAvoidance, ForwardBlockedTurnsTowardsTheFreerSideThenMovesOn) {
  // Front point at -16.7 deg, 0.52 m (< front_clearance 0.55); the right is
  // nearer (0.5 m) than the empty left: one 30 deg turn left frees the front.
  PaperAvoidance strategy;
  const FakeRobot left = ForwardBlocked(-0.15, -0.5, strategy);
  EXPECT_LE(YawDeg(left), 30.0 + 1e-9);
  EXPECT_GE(YawDeg(left), 30.0 - kTurnTol - 1e-9);
  EXPECT_NEAR(std::hypot(left.x(), left.y()), 0.05, kMoveTol + 1e-9);
  EXPECT_NEAR(std::atan2(left.y(), left.x()), left.yaw(), 1e-6);
  // Mirrored: turns right.
  PaperAvoidance mirrored;
  const FakeRobot right = ForwardBlocked(0.15, 0.5, mirrored);
  EXPECT_GE(YawDeg(right), -30.0 - 1e-9);
  EXPECT_LE(YawDeg(right), -30.0 + kTurnTol + 1e-9);
}

TEST(PaperAvoidance, ForwardBlockedTurnsAgainWhileTheFrontStaysBlocked) {
  // Dead ahead at 0.45 m: after 30 deg it is at -30 deg, still in front and
  // still too near; a second turn (60 deg) puts it in the right sector.
  PaperAvoidance strategy;
  const FakeRobot robot = ForwardBlocked(0.0, -0.5, strategy);
  EXPECT_LE(YawDeg(robot), 60.0 + 1e-9);
  EXPECT_GE(YawDeg(robot), 60.0 - 2 * kTurnTol - 1e-9);
  EXPECT_NEAR(std::hypot(robot.x(), robot.y()), 0.05, kMoveTol + 1e-9);
}

TEST(PaperAvoidance, ForwardBlockedEverywhereStopsAfterMaxRecursionTurns) {
  FakeRobot robot;
  robot.SetRobotFramePoints({{0.4, 0.0}});  // turns with the robot: never frees
  PaperAvoidanceOptions options;
  options.max_recursion = 3;
  PaperAvoidance strategy(options);
  const DriveGoal goal = Goal(0, robot.clock_s());
  DriveStepReport r = strategy.Step(robot, goal);
  EXPECT_STREQ(r.event, "forward_blocked");
  for (int i = 0; i < 2000 && r.avoiding; ++i) {
    robot.Advance(kDt);
    r = strategy.Step(robot, goal);
  }
  EXPECT_STREQ(r.event, "boxed_in");
  EXPECT_STREQ(strategy.last_event(), "boxed_in");
  EXPECT_TRUE(r.waiting_for_heading);
  EXPECT_FALSE(r.manoeuvre_started);
  EXPECT_NEAR(YawDeg(robot), 90.0, 3 * kTurnTol);  // 3 x 30 deg left (tie: the side of e = 0)
  EXPECT_EQ(robot.x(), 0.0);
  EXPECT_EQ(robot.y(), 0.0);
}

TEST(PaperAvoidance, ZeroSpeedStopsAndForgetsTheManoeuvre) {
  FakeRobot robot;
  PaperAvoidance strategy;
  DriveStepReport r = strategy.Step(robot, Goal(0, robot.clock_s(), 0.0));
  EXPECT_FALSE(r.manoeuvre_started || r.avoiding || r.waiting_for_heading || r.failed);
  ASSERT_FALSE(robot.commands().empty());
  EXPECT_TRUE(robot.commands().back().stop);

  robot.SetRobotFramePoints({{0.0, 0.35}});
  EXPECT_TRUE(strategy.Step(robot, Goal(60, robot.clock_s())).avoiding);
  robot.Advance(kDt);
  r = strategy.Step(robot, Goal(60, robot.clock_s(), 0.0));
  EXPECT_FALSE(r.avoiding || r.waiting_for_heading);
  EXPECT_TRUE(robot.commands().back().stop);
  // Forgotten: the rule starts over (a new manoeuvre, not the old one's tail).
  robot.Advance(kDt);
  EXPECT_TRUE(strategy.Step(robot, Goal(60, robot.clock_s())).manoeuvre_started);
  strategy.Halt(robot);
  EXPECT_TRUE(robot.commands().back().stop);
  robot.Advance(kDt);
  EXPECT_TRUE(strategy.Step(robot, Goal(60, robot.clock_s())).manoeuvre_started);
}

TEST(PaperAvoidance, FreeDrivingConvergesOnTheHeading) {
  FakeRobot robot;
  PaperAvoidance strategy;
  for (int i = 0; i < 200; ++i) {
    const DriveStepReport r = strategy.Step(robot, Goal(15, robot.clock_s()));
    EXPECT_FALSE(r.manoeuvre_started || r.avoiding || r.failed);
    const testing::FakeCommand& c = robot.commands().back();
    EXPECT_GT(c.v_mps, 0.15 - 1e-12);  // at least half speed below the turn threshold
    EXPECT_LE(c.v_mps, 0.3);
    robot.Advance(kDt);
  }
  EXPECT_NEAR(YawDeg(robot), 15.0, 0.01);
  EXPECT_GT(std::hypot(robot.x(), robot.y()), 0.28 * 200 * kDt);

  // Across +-180 deg: from 170 deg to -170 deg is 20 deg to the left.
  FakeRobot wrapped(0, 0, DegToRad(170));
  PaperAvoidance other;
  other.Step(wrapped, Goal(-170, wrapped.clock_s()));
  EXPECT_GT(wrapped.commands().back().w_rad_s, 0.0);
}

TEST(PaperAvoidance, ALegOfARobotThatDoesNotMoveEndsAfterTheTimeout) {
  FakeRobot robot;
  robot.SetSpeedLimits(0.0, 0.0);  // accepts every command, never moves
  robot.SetRobotFramePoints({{0.0, 0.35}});
  PaperAvoidance strategy;  // manoeuvre_timeout_s = 10 per leg
  const DriveStepReport end = RunManoeuvre(strategy, robot, Goal(60, robot.clock_s()), "turn_blocked");
  EXPECT_TRUE(end.waiting_for_heading);
  // Two legs (turn, move), each given up just after 10 s.
  EXPECT_GT(robot.time_s(), 20.0);
  EXPECT_LT(robot.time_s(), 20.0 + 3 * kDt);
}

TEST(PaperAvoidance, ARefusedCallIsReportedAsFailure) {
  for (int which = 0; which < 3; ++which) {
    FakeRobot robot;
    testing::FakeRobot::Refusals refusals;
    refusals.pose = which == 0;
    refusals.sensing = which == 1;
    refusals.commands = which == 2;
    robot.Refuse(refusals);
    PaperAvoidance strategy;
    EXPECT_TRUE(strategy.Step(robot, Goal(0, robot.clock_s())).failed) << which;
  }
}

// A wall (points every 2 cm) across the path of a robot told to keep heading
// east, seen through the simulator's sonar ring, a fresh heading every 0.2 s.
TEST(PaperAvoidance, ClosedLoopPastAWallNeverComesCloserThanTheRobotRadius) {
  FakeRobot robot;
  std::vector<FakePoint> wall;
  for (double y = -1.0; y <= 1.0 + 1e-9; y += 0.02) wall.push_back({1.5, y});
  robot.SetWorldPoints(wall);
  robot.SetSonarRing(testing::SonarRing::Pioneer());
  PaperAvoidance strategy;
  double stamp = robot.clock_s();
  int manoeuvres = 0, steps = 0;
  for (; steps < 6000 && robot.x() < 2.5; ++steps) {
    if (steps % 4 == 0) stamp = robot.clock_s();
    const DriveStepReport r = strategy.Step(robot, Goal(0, stamp));
    ASSERT_FALSE(r.failed);
    manoeuvres += r.manoeuvre_started;
    robot.Advance(kDt);
  }
  EXPECT_GT(manoeuvres, 0);
  EXPECT_GT(robot.min_world_clearance_m(), 0.26);  // the robot's radius
  EXPECT_GE(robot.x(), 2.5) << "did not get past the wall in " << steps * kDt << " s";
  std::printf("wall: %d manoeuvres, %.1f s, min clearance %.3f m, end (%.2f, %.2f)\n", manoeuvres,
              steps * kDt, robot.min_world_clearance_m(), robot.x(), robot.y());
}

TEST(PaperAvoidanceOptions, DefaultsAreValidAndTheFileIsReadStrictly) {
  EXPECT_FALSE(PaperAvoidanceOptions{}.Validate().has_value());
  const auto ini = config::IniFile::FromString(
      "[navigation_paper_avoidance]\nescape_turn_deg = 15\nmax_turn_rate_deg_s = 90\nmax_recursion = 4\n"
      "front_clearance_m = 0.6\n",
      "nav.ini");
  const auto o = config::LoadOptions<PaperAvoidanceOptions>(ini.Section("navigation_paper_avoidance"));
  EXPECT_NEAR(o.escape_turn_rad, DegToRad(15), 1e-12);
  EXPECT_NEAR(o.max_turn_rate_rad_s, DegToRad(90), 1e-12);
  EXPECT_EQ(o.max_recursion, 4);
  EXPECT_EQ(o.front_clearance_m, 0.6);
  EXPECT_EQ(o.back_up_m, 0.10);  // absent: the default
  ini.ExpectAllConsumed();

  const auto bad = config::IniFile::FromString("[navigation_paper_avoidance]\nside_clearance_m = -0.1\n", "nav.ini");
  EXPECT_NE(testing::ConfigErrorOf([&] {
              config::LoadOptions<PaperAvoidanceOptions>(bad.Section("navigation_paper_avoidance"));
            }).find("nav.ini [navigation_paper_avoidance] side_clearance_m"),
            std::string::npos);
  const auto crossed = config::IniFile::FromString(
      "[navigation_paper_avoidance]\nfront_half_angle_deg = 60\nside_half_angle_deg = 50\n", "nav.ini");
  EXPECT_NE(testing::ConfigErrorOf([&] {
              config::LoadOptions<PaperAvoidanceOptions>(crossed.Section("navigation_paper_avoidance"));
            }).find("side_half_angle_rad"),
            std::string::npos);
  PaperAvoidanceOptions code;
  code.free_turn_rad = 0.0;
  EXPECT_NE(code.Validate().value_or("").find("free_turn_rad"), std::string::npos);
  EXPECT_THROW(PaperAvoidance{code}, ConfigError);
}

}  // namespace
}  // namespace evermap::navigation
