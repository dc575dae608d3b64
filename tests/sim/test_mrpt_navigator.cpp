// MRPT's own reactive navigator (CReactiveNavigationSystem, PTG-based)
// drives the simulated robot through SimNavInterface on the simulated
// clock, across the empty office at night, sensing obstacles by sonar.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/nav/reactive/CReactiveNavigationSystem.h>

#include "evermap/sim/nav_interface.h"
#include "evermap/sim/world.h"
#include "test_files.h"

namespace evermap::sim {
namespace {

// MRPT's own example configuration of its reactive navigator (three
// diff-drive PTGs, full-evaluation holonomic method; Debian's mrpt-common),
// with the simulated robot's footprint and speed limits.
mrpt::config::CConfigFileMemory NavigatorConfig(const RigOptions& rig) {
  const std::string path = "/usr/share/mrpt/config_files/navigation-ptgs/reactive2d_config.ini";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path << " (package mrpt-common)";
  std::stringstream text;
  text << in.rdbuf();
  mrpt::config::CConfigFileMemory config(text.str());
  const double r = rig.robot.radius_m;
  const std::string xs = std::to_string(-r) + " " + std::to_string(r) + " " + std::to_string(r) + " " + std::to_string(-r);
  const std::string ys = std::to_string(r) + " " + std::to_string(r) + " " + std::to_string(-r) + " " + std::to_string(-r);
  config.write("CReactiveNavigationSystem", "RobotModel_shape2D_xs", xs);
  config.write("CReactiveNavigationSystem", "RobotModel_shape2D_ys", ys);
  config.write("CReactiveNavigationSystem", "RobotModel_circular_shape_radius", r);
  const double v = 0.9 * rig.robot.max_speed_mps;
  config.write("CAbstractPTGBasedReactive", "robotMax_V_mps", v);
  for (int k = 0; k < 3; ++k) config.write("CReactiveNavigationSystem", "PTG" + std::to_string(k) + "_v_max_mps", v);
  return config;
}

TEST(MrptNavigator, ReachesATargetAcrossTheOfficeWithoutCollision) {
  const World world = World::Load(std::string(EVERMAP_SOURCE_DIR) + "/ini/worlds/office.ini");
  const RigOptions rig;
  const Ticks start = ParseIsoUtc("2026-11-07T23:00");  // Saturday night: an empty office
  Environment environment(world, rig.robot.height_m);
  // The route's south leg: from node 1 to node 4, 7 m east.
  const Eigen::Vector2d from = world.route()[0].xy, to = world.route()[3].xy;
  SimRobot robot(rig.robot, rig.odometry, {from.x(), from.y(), 0.0}, 17);
  SimNavInterface robot_interface(robot, environment, rig, start, 17);

  // MRPT caches the PTGs' collision grids as files in the working directory:
  // keep them in a temporary one.
  evermap::testing::TempDir logs;
  const std::filesystem::path previous_cwd = std::filesystem::current_path();
  std::filesystem::current_path(logs.path());
  mrpt::nav::CReactiveNavigationSystem navigator(robot_interface, false, false, logs.path().string());
  navigator.setMinLoggingLevel(mrpt::system::LVL_ERROR);
  navigator.loadConfigFile(NavigatorConfig(rig));
  navigator.initialize();
  mrpt::nav::CAbstractNavigator::TNavigationParams params;
  params.target.target_coords = mrpt::math::TPose2D(to.x(), to.y(), 0.0);
  params.target.targetAllowedDistance = 0.3f;
  navigator.navigate(&params);

  // Navigator at 10 Hz, robot at 50 Hz, for at most 120 simulated seconds.
  int cycles = 0;
  for (; cycles < 1200 && navigator.getCurrentState() == mrpt::nav::CAbstractNavigator::NAVIGATING; ++cycles) {
    navigator.navigationStep();
    for (int i = 0; i < 5; ++i) robot_interface.Step();
  }
  EXPECT_EQ(navigator.getCurrentState(), mrpt::nav::CAbstractNavigator::IDLE);
  EXPECT_TRUE(robot_interface.collisions().empty());
  // The navigator steers by odometry; the truth is within the target radius
  // plus the odometry drift over 7 m.
  EXPECT_LT((robot_interface.true_pose().head<2>() - to).norm(), 0.6);
  EXPECT_GT(cycles, 150);  // 7 m at <= 0.45 m/s take at least 15 s
  // The simulated clock drove MRPT's: its now() is the simulated time.
  EXPECT_EQ(mrpt::Clock::now().time_since_epoch().count(), robot_interface.now());
  std::filesystem::current_path(previous_cwd);
}

}  // namespace
}  // namespace evermap::sim
