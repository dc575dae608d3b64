// The robot-base plugin loader (navigation/robot_plugin.h) against fixture
// libraries (robot_plugin_fixtures/, each a way a plugin can be wrong), and
// the shipped skeleton plugin (examples/robot_plugin) loaded through it:
// every failure is a ConfigError naming the file and what is wrong; the
// robot is destroyed exactly once, by the plugin, when the loader goes.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cmath>
#include <fstream>
#include <string>

#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/kinematics/CVehicleVelCmd_Holo.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include "evermap/core/error.h"
#include "evermap/navigation/robot_plugin.h"
#include "test_files.h"

namespace evermap::navigation {
namespace {

using evermap::testing::TempDir;

std::string Fixture(const std::string& name) {
  return std::string(EVERMAP_ROBOT_FIXTURE_DIR) + "/librobot_fixture_" + name + ".so";
}

// The ConfigError message of constructing a loader for `path` (and creating
// the robot from `section` when the library loads).
std::string LoadError(const std::string& path, const std::string& section = "") {
  try {
    RobotPlugin plugin(path);
    if (!section.empty()) plugin.CreateRobot("robot.ini", section);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

void ExpectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "\"" << part << "\" not in: " << text;
}

TEST(RobotPluginLoader, MissingFileIsNamed) {
  const std::string e = LoadError("/nonexistent/libmybase.so");
  ExpectContains(e, "robot plugin /nonexistent/libmybase.so: no such file");
}

TEST(RobotPluginLoader, AFileThatIsNoLibraryGivesTheLinkersReason) {
  TempDir dir;
  const std::string path = (dir / "libtext.so").string();
  std::ofstream(path) << "not an ELF file\n";
  const std::string e = LoadError(path);
  ExpectContains(e, "robot plugin " + path + ": cannot load it: ");
  ExpectContains(e, "libtext.so");  // dlerror names the file too
}

TEST(RobotPluginLoader, ALibraryWithoutTheFunctionsNamesAllThree) {
  const std::string e = LoadError(Fixture("no_symbols"));
  ExpectContains(e, "robot plugin " + Fixture("no_symbols") + ": not an evermap robot plugin");
  ExpectContains(e, "evermap_robot_plugin_abi_version, evermap_create_robot, evermap_destroy_robot");
}

TEST(RobotPluginLoader, AMissingFunctionIsNamed) {
  const std::string e = LoadError(Fixture("missing_destroy"));
  ExpectContains(e, "does not export evermap_destroy_robot (");
  EXPECT_EQ(e.find("evermap_create_robot"), std::string::npos) << e;
}

TEST(RobotPluginLoader, WrongAbiVersionIsRejectedBeforeCreate) {
  const std::string e = LoadError(Fixture("wrong_abi"));
  ExpectContains(e, "robot plugin " + Fixture("wrong_abi") + ": plugin ABI version 2, this evermap needs 1");
}

TEST(RobotPluginLoader, CreateFailureCarriesThePluginsMessage) {
  const std::string e = LoadError(Fixture("failing_create"), "robot");
  ExpectContains(e, "robot plugin " + Fixture("failing_create") + ": cannot create the robot from [robot] of robot.ini: "
                    "robot.ini [robot] device = /dev/fixture0: no base answers");
  ExpectContains(LoadError(Fixture("failing_create"), "silent"), "the plugin gave no message");
  ExpectContains(LoadError(Fixture("failing_create"), "throw"), "evermap_create_robot threw (it must not): fixture exception");
}

TEST(RobotPluginLoader, TheRobotIsDestroyedOnceByThePluginWhenTheLoaderGoes) {
  void* lib = nullptr;
  const auto counter = [&](const char* name) { return reinterpret_cast<int (*)()>(dlsym(lib, name))(); };
  {
    RobotPlugin plugin(Fixture("counting"));
    EXPECT_EQ(plugin.abi_version(), 1);
    EXPECT_EQ(plugin.robot(), nullptr);
    mrpt::nav::CRobot2NavInterface& robot = plugin.CreateRobot("a.ini", "base");
    EXPECT_EQ(plugin.robot(), &robot);
    EXPECT_THROW(plugin.CreateRobot("a.ini", "base"), std::logic_error);
    lib = dlopen(Fixture("counting").c_str(), RTLD_NOW | RTLD_NOLOAD);
    ASSERT_NE(lib, nullptr);
    EXPECT_EQ(counter("evermap_fixture_created"), 1);
    EXPECT_EQ(counter("evermap_fixture_destroyed"), 0);
    EXPECT_STREQ(reinterpret_cast<const char* (*)()>(dlsym(lib, "evermap_fixture_last_args"))(), "a.ini|base");
  }
  EXPECT_EQ(counter("evermap_fixture_destroyed"), 1);
  { RobotPlugin unused(Fixture("counting")); }  // no robot: nothing destroyed
  EXPECT_EQ(counter("evermap_fixture_destroyed"), 1);
  dlclose(lib);
}

// The skeleton users copy (examples/robot_plugin): ABI 1, its INI section
// read strictly, link = serial failing with the message the skeleton
// defines until the user writes it, link = loopback a working interface.
class ExamplePlugin : public ::testing::Test {
 protected:
  std::string Ini(const std::string& body) {
    const std::string path = (dir_ / "base.ini").string();
    std::ofstream(path) << "[robot]\n" << body;
    return path;
  }
  TempDir dir_;
};

TEST_F(ExamplePlugin, LoadsWithTheCurrentAbi) {
  RobotPlugin plugin(EVERMAP_EXAMPLE_PLUGIN);
  EXPECT_EQ(plugin.abi_version(), 1);
}

TEST_F(ExamplePlugin, ShippedIniCreatesTheLoopbackRobot) {
  RobotPlugin plugin(EVERMAP_EXAMPLE_PLUGIN);
  EXPECT_NO_THROW(plugin.CreateRobot(EVERMAP_SOURCE_DIR "/examples/robot_plugin/my_base.ini", "robot"));
}

TEST_F(ExamplePlugin, ConfigurationErrorsNameFileSectionAndKey) {
  const std::string ini = Ini("link = loopback\nmax_speed_mps = 0.5x\n");
  const auto create_error = [&](const std::string& file, const std::string& section) {
    RobotPlugin plugin(EVERMAP_EXAMPLE_PLUGIN);
    try {
      plugin.CreateRobot(file, section);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ExpectContains(create_error(ini, "robot"), ini + " [robot] max_speed_mps = \"0.5x\": expected a number in [");
  ExpectContains(create_error(ini, "base"), ini + " [base]: no such section");
  ExpectContains(create_error(Ini("link = loopback\nmax_sped_mps = 1\n"), "robot"), "[robot]: unknown key \"max_sped_mps\"");
  ExpectContains(create_error(Ini("device = /dev/ttyUSB0\n"), "robot"), "[robot]: missing key \"link\" (serial or loopback)");
  ExpectContains(create_error(Ini("link = serial\ndevice = /dev/ttyS9\n"), "robot"),
                 "cannot create the robot from [robot] of " + ini +
                     ": link = serial on /dev/ttyS9: not written yet (fill in the TODOs of "
                     "examples/robot_plugin/serial_link.cpp)");
}

TEST_F(ExamplePlugin, LoopbackRobotKeepsTheInterfaceContract) {
  RobotPlugin plugin(EVERMAP_EXAMPLE_PLUGIN);
  mrpt::nav::CRobot2NavInterface& robot =
      plugin.CreateRobot(Ini("link = loopback\nmax_speed_mps = 0.4\nmax_turn_rate_rad_s = 0.5\ncommand_timeout_s = 10\n"), "robot");
  mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
  cmd.lin_vel = 2.0;  // clamped to 0.4
  cmd.ang_vel = -3.0;  // clamped to -0.5
  ASSERT_TRUE(robot.changeSpeeds(cmd));
  mrpt::math::TPose2D pose, odometry;
  mrpt::math::TTwist2D velocity;
  mrpt::system::TTimeStamp stamp;
  std::string frame;
  ASSERT_TRUE(robot.getCurrentPoseAndSpeeds(pose, velocity, stamp, odometry, frame));
  EXPECT_EQ(pose, odometry);
  EXPECT_EQ(frame, "odom");
  EXPECT_NE(stamp, mrpt::system::TTimeStamp());
  EXPECT_DOUBLE_EQ(std::hypot(velocity.vx, velocity.vy), 0.4);
  EXPECT_DOUBLE_EQ(velocity.omega, -0.5);
  // Only differential-drive commands.
  mrpt::kinematics::CVehicleVelCmd_Holo holo;
  EXPECT_FALSE(robot.changeSpeeds(holo));
  mrpt::maps::CSimplePointsMap obstacles;
  EXPECT_TRUE(robot.senseObstacles(obstacles, stamp));
  EXPECT_EQ(obstacles.size(), 0u);
  ASSERT_TRUE(robot.stop(true));
  ASSERT_TRUE(robot.getCurrentPoseAndSpeeds(pose, velocity, stamp, odometry, frame));
  EXPECT_EQ(velocity.vx, 0.0);
  EXPECT_EQ(velocity.omega, 0.0);
  const auto stop_cmd = std::dynamic_pointer_cast<mrpt::kinematics::CVehicleVelCmd_DiffDriven>(robot.getStopCmd());
  ASSERT_TRUE(stop_cmd);
  EXPECT_EQ(stop_cmd->lin_vel, 0.0);
}

}  // namespace
}  // namespace evermap::navigation
