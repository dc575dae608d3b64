// PtgAvoidance through MRPT's navigator, on the simulated robot: its
// options (the evermap section and MRPT's own sections, read strictly), and
// a drive towards a fixed heading that a straight drive cannot survive.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "evermap/core/angles.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/logging.h"
#include "evermap/navigation/ptg_avoidance.h"
#include "evermap/sim/footprint.h"
#include "evermap/sim/nav_interface.h"
#include "evermap/sim/world.h"
#include "ptg_ini_text.h"
#include "test_files.h"

namespace evermap::navigation {
namespace {

using testing::ShippedNavigationIni;

// The ConfigError FromIni throws for `text`, or "" if it loads.
std::string LoadError(const std::string& text) {
  try {
    PtgAvoidanceOptions::FromIni(config::IniFile::FromString(text, "nav.ini"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// The shipped INI text with one line replaced.
std::string Edited(const std::string& find, const std::string& replace) {
  std::string text = ShippedNavigationIni();
  const auto at = text.find(find);
  EXPECT_NE(at, std::string::npos) << find;
  if (at != std::string::npos) text.replace(at, find.size(), replace);
  return text;
}

TEST(PtgAvoidanceOptions, DefaultsAreValid) {
  const PtgAvoidanceOptions o;
  EXPECT_EQ(o.Validate(), std::nullopt);
  EXPECT_EQ(o.mrpt.size(), PtgAvoidanceOptions::MrptSectionNames().size());
}

TEST(PtgAvoidanceOptions, ShippedIniEqualsTheDefaults) {
  const config::IniFile ini = config::IniFile::FromString(ShippedNavigationIni(), "nav.ini");
  const PtgAvoidanceOptions o = PtgAvoidanceOptions::FromIni(ini);
  const PtgAvoidanceOptions defaults;
  EXPECT_EQ(o.mrpt, defaults.mrpt);
  EXPECT_EQ(o.target_distance_m, defaults.target_distance_m);
  EXPECT_EQ(o.holonomic_method, defaults.holonomic_method);
  EXPECT_EQ(o.robot_radius_m, defaults.robot_radius_m);
  EXPECT_EQ(o.robot_shape_vertices, defaults.robot_shape_vertices);
  EXPECT_NEAR(o.avoid_deviation_rad, defaults.avoid_deviation_rad, 1e-15);
  EXPECT_EQ(o.avoid_release_s, defaults.avoid_release_s);
}

TEST(PtgAvoidanceOptions, EveryHolonomicMethodLoads) {
  for (const char* m : {"CHolonomicND", "CHolonomicVFF", "CHolonomicFullEval"}) {
    const std::string text = Edited("holonomic_method = CHolonomicFullEval", std::string("holonomic_method = ") + m);
    EXPECT_EQ(LoadError(text), "") << m;
  }
}

TEST(PtgAvoidanceOptions, UnknownKeyInAnMrptSectionIsRejected) {
  const std::string error = LoadError(Edited("TOO_CLOSE_OBSTACLE = 0.15\nTARGET_SLOW_APPROACHING_DISTANCE = 0.6",
                                             "TOO_CLOSE_OBSTACLES = 0.15\nTARGET_SLOW_APPROACHING_DISTANCE = 0.6"));
  EXPECT_NE(error.find("nav.ini [CHolonomicND] TOO_CLOSE_OBSTACLES"), std::string::npos) << error;
  EXPECT_NE(error.find("did you mean \"TOO_CLOSE_OBSTACLE\""), std::string::npos) << error;
  // Also in a section of a component this configuration does not use, and
  // in the navigator's own sections.
  const std::string e2 = LoadError(Edited("TARGET_ATTRACTIVE_FORCE = 20", "TARGET_ATTRACTIVE_FORCE = 20\nforce = 1"));
  EXPECT_NE(e2.find("[CHolonomicVFF] force: unknown key"), std::string::npos) << e2;
  const std::string e3 = LoadError(Edited("PTG2_K = -1.0", "PTG2_K = -1.0\nPTG3_K = 1.0"));
  EXPECT_NE(e3.find("[CReactiveNavigationSystem] PTG3_K: unknown key"), std::string::npos) << e3;
}

TEST(PtgAvoidanceOptions, UnknownHolonomicMethodIsRejected) {
  const std::string error =
      LoadError(Edited("holonomic_method = CHolonomicFullEval", "holonomic_method = CHolonomicBug"));
  EXPECT_NE(error.find("nav.ini [navigation_ptg] holonomic_method"), std::string::npos) << error;
  EXPECT_NE(error.find("CHolonomicBug"), std::string::npos) << error;
}

TEST(PtgAvoidanceOptions, KeysOwnedByTheEvermapSectionAreRejectedInMrptSections) {
  const std::string error =
      LoadError(Edited("ref_distance = 5.0", "ref_distance = 5.0\nholonomic_method = CHolonomicND"));
  EXPECT_NE(error.find("[CAbstractPTGBasedReactive] holonomic_method: set by [navigation_ptg]"), std::string::npos)
      << error;
  const std::string e2 =
      LoadError(Edited("PTG_COUNT = 3", "PTG_COUNT = 3\nRobotModel_circular_shape_radius = 0.5"));
  EXPECT_NE(e2.find("RobotModel_circular_shape_radius: set by [navigation_ptg] robot_radius_m"), std::string::npos)
      << e2;
}

TEST(PtgAvoidanceOptions, ValuesMrptWouldMisreadAreRejected) {
  const std::string number = LoadError(Edited("ref_distance = 5.0", "ref_distance = 3xyz"));
  EXPECT_NE(number.find("[CAbstractPTGBasedReactive] ref_distance: \"3xyz\": expected a number"), std::string::npos)
      << number;
  const std::string flag = LoadError(Edited("use_delays_model = false", "use_delays_model = nope"));
  EXPECT_NE(flag.find("use_delays_model: \"nope\": expected true or false"), std::string::npos) << flag;
  // What MRPT's own loader refuses: an unknown PTG class, a missing required key.
  const std::string ptg = LoadError(Edited("PTG0_Type = CPTG_DiffDrive_C", "PTG0_Type = CPTG_Nope"));
  EXPECT_NE(ptg.find("MRPT's navigator rejects the configuration"), std::string::npos) << ptg;
  const std::string missing = LoadError(Edited("robotMax_V_mps = 0.5", ""));
  EXPECT_NE(missing.find("MRPT's navigator rejects the configuration"), std::string::npos) << missing;
  EXPECT_NE(missing.find("robotMax_V_mps"), std::string::npos) << missing;
}

TEST(PtgAvoidanceOptions, ValidateNamesTheFieldOrSection) {
  PtgAvoidanceOptions o;
  o.target_distance_m = 0.1;
  EXPECT_NE(o.Validate().value_or("").find("target_distance_m"), std::string::npos);
  o = PtgAvoidanceOptions();
  o.mrpt["CHolonomicNDX"]["a"] = "1";
  EXPECT_NE(o.Validate().value_or("").find("[CHolonomicNDX]: not a section"), std::string::npos) << *o.Validate();
}

// ---------------------------------------------------------------------------
// Driving in the simulated office.

// Day 27 (a Saturday), noon: the delivered parcel (0.8 m box, centre
// (14.45, 5.5), yaw 12 deg) stands east of the route's east leg and the
// office is otherwise empty. The robot starts 3.5 m south of its centre facing
// north and is asked to keep heading north, at 0.3 m/s.
constexpr double kStartX = 14.45, kStartY = 2.0, kHeading = M_PI / 2;
constexpr double kSpeed = 0.3;
constexpr double kControlPeriodS = 0.1;  // 10 Hz control, 50 Hz simulation

struct Office {
  Office()
      : world(sim::World::Load((evermap::testing::SourceDir() / "ini/worlds/office.ini").string())),
        start(ParseIsoUtc("2026-11-28T12:00")),
        environment(world, rig.robot.height_m),
        robot(rig.robot, rig.odometry, {kStartX, kStartY, kHeading}, 7),
        robot_interface(robot, environment, rig, start, 7) {}
  // True clearance between the robot's disk and the nearest obstacle.
  double Clearance() {
    double d = std::numeric_limits<double>::infinity();
    const Eigen::Vector2d p = robot_interface.true_pose().head<2>();
    for (const auto& o : environment.ObstaclesAt(robot_interface.now())) d = std::min(d, sim::DistanceTo(o, p));
    return d - rig.robot.radius_m;
  }
  void Advance() {
    for (int i = 0; i < 5; ++i) robot_interface.Step();
  }
  sim::World world;
  sim::RigOptions rig;
  Ticks start;
  sim::Environment environment;
  sim::SimRobot robot;
  sim::SimNavInterface robot_interface;
};

TEST(PtgAvoidance, AStraightDriveAlongTheHeadingHitsTheParcel) {
  Office office;
  for (int k = 0; k < 200 && office.robot_interface.collisions().empty(); ++k) {
    const double yaw = office.robot.odometry_pose().z();
    office.robot.Command(kSpeed, 2.0 * WrapToPi(kHeading - yaw));
    office.Advance();
  }
  ASSERT_FALSE(office.robot_interface.collisions().empty());
  const sim::Collision& c = office.robot_interface.collisions().front();
  std::printf("[straight] hit %s after %.1f s at (%.2f, %.2f)\n", office.world.ObjectName(c.object_id).c_str(),
              c.time_s, c.pose.x(), c.pose.y());
  EXPECT_NE(office.world.ObjectName(c.object_id), "structure");
  EXPECT_LT(c.pose.y(), 5.5);  // stopped at the parcel's south face
}

// Each holonomic method MRPT offers, chosen in [navigation_ptg].
class PtgAvoidanceDrive : public ::testing::TestWithParam<HolonomicMethod> {};

TEST_P(PtgAvoidanceDrive, GetsPastTheParcelWithoutCollisionThroughMrptsNavigator) {
  Office office;
  PtgAvoidanceOptions options;
  options.holonomic_method = GetParam();
  PtgAvoidance avoidance(options, office.robot_interface);
  EXPECT_EQ(avoidance.name(), "ptg");
  DriveGoal goal;
  goal.heading_rad = kHeading;
  goal.speed_mps = kSpeed;
  double closest = std::numeric_limits<double>::infinity();
  int manoeuvres = 0, avoiding_steps = 0, failures = 0;
  double widest = 0.0;  // largest |x - kStartX|: how far it swerved
  int k = 0;
  for (; k < 400 && office.robot_interface.true_pose().y() < 7.5; ++k) {
    goal.heading_stamp_s = office.robot.time_s();
    const DriveStepReport r = avoidance.Step(office.robot_interface, goal);
    manoeuvres += r.manoeuvre_started;
    avoiding_steps += r.avoiding;
    failures += r.failed;
    office.Advance();
    closest = std::min(closest, office.Clearance());
    widest = std::max(widest, std::abs(office.robot_interface.true_pose().x() - kStartX));
  }
  const Eigen::Vector3d end = office.robot_interface.true_pose();
  std::printf("[ptg %s] %.1f s simulated: end (%.2f, %.2f), closest approach %.3f m, %d manoeuvres, %d avoiding steps, "
              "swerved %.2f m sideways\n",
              HolonomicMethodName(GetParam()), k * kControlPeriodS, end.x(), end.y(), closest, manoeuvres, avoiding_steps, widest);
  EXPECT_TRUE(office.robot_interface.collisions().empty());
  EXPECT_EQ(failures, 0) << avoidance.last_error();
  EXPECT_GE(end.y(), 7.5);  // 1.6 m past the parcel's north face
  EXPECT_GT(closest, 0.05);  // the PTGs keep a 0.30 m disk clear, the robot's is 0.26 m
  EXPECT_GE(manoeuvres, 1);
  EXPECT_LE(manoeuvres, 3);  // one parcel, not a flicker of manoeuvres
  EXPECT_GT(widest, 0.4);  // it went round (the box's half width is 0.4 m), not through
  avoidance.Halt(office.robot_interface);
  for (int i = 0; i < 10; ++i) office.Advance();  // 1 s: five time constants of the drive
  EXPECT_LT(std::abs(office.robot.speed_mps()), 0.05);
}

INSTANTIATE_TEST_SUITE_P(HolonomicMethods, PtgAvoidanceDrive,
                         ::testing::Values(HolonomicMethod::kFullEval, HolonomicMethod::kND, HolonomicMethod::kVFF),
                         [](const ::testing::TestParamInfo<HolonomicMethod>& info) {
                           return std::string(HolonomicMethodName(info.param));
                         });

TEST(PtgAvoidance, ZeroSpeedStandsStill) {
  Office office;
  PtgAvoidance avoidance(PtgAvoidanceOptions{}, office.robot_interface);
  DriveGoal goal;
  goal.heading_rad = kHeading;
  goal.speed_mps = 0.0;
  for (int k = 0; k < 20; ++k) {
    const DriveStepReport r = avoidance.Step(office.robot_interface, goal);
    EXPECT_FALSE(r.failed);
    EXPECT_FALSE(r.avoiding);
    office.Advance();
  }
  EXPECT_LT((office.robot_interface.true_pose().head<2>() - Eigen::Vector2d(kStartX, kStartY)).norm(), 1e-9);
}

// A robot that is not the one PtgAvoidance was built for (never driven).
struct OtherRobot : mrpt::nav::CRobot2NavInterface {
  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D&, mrpt::math::TTwist2D&, mrpt::system::TTimeStamp&,
                               mrpt::math::TPose2D&, std::string&) override {
    return false;
  }
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd&) override { return false; }
  bool stop(bool) override { return false; }
  mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override { return nullptr; }
  mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override { return nullptr; }
  bool senseObstacles(mrpt::maps::CSimplePointsMap&, mrpt::system::TTimeStamp&) override { return false; }
};

// A robot whose drive refuses every velocity command.
class RefusingRobot : public sim::SimNavInterface {
 public:
  using SimNavInterface::SimNavInterface;
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd&) override { return false; }
};

TEST(PtgAvoidance, ARefusedCommandIsReportedAsAFailure) {
  const sim::World world = sim::World::Load((evermap::testing::SourceDir() / "ini/worlds/office.ini").string());
  const sim::RigOptions rig;
  sim::Environment environment(world, rig.robot.height_m);
  sim::SimRobot robot(rig.robot, rig.odometry, {kStartX, kStartY, kHeading}, 7);
  RefusingRobot robot_interface(robot, environment, rig, ParseIsoUtc("2026-11-28T12:00"), 7);
  std::FILE* log_file = std::tmpfile();
  ASSERT_NE(log_file, nullptr);
  const Logger log(LogLevel::kWarn, log_file);
  PtgAvoidance avoidance(PtgAvoidanceOptions{}, robot_interface, &log);
  DriveGoal goal;
  goal.heading_rad = kHeading;
  for (int k = 0; k < 3; ++k) {  // and again: each step retries and fails anew
    const DriveStepReport r = avoidance.Step(robot_interface, goal);
    EXPECT_TRUE(r.failed);
    EXPECT_STREQ(r.event, "navigator_error");
    EXPECT_NE(avoidance.last_error().find("changeSpeeds"), std::string::npos) << avoidance.last_error();
    for (int i = 0; i < 5; ++i) robot_interface.Step();
  }
  // MRPT's own error message went to the logger.
  std::rewind(log_file);
  std::string logged(4096, '\0');
  logged.resize(std::fread(logged.data(), 1, logged.size(), log_file));
  std::fclose(log_file);
  EXPECT_NE(logged.find("MRPT navigator: "), std::string::npos) << logged;
  EXPECT_NE(logged.find("changeSpeeds"), std::string::npos) << logged;
  // Another robot than the one it was built for is a programming error.
  OtherRobot other;
  EXPECT_THROW(avoidance.Step(other, goal), std::logic_error);
  EXPECT_THROW(avoidance.Halt(other), std::logic_error);
}

}  // namespace
}  // namespace evermap::navigation
