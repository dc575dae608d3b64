// The shared simulation (sim/shared_simulation.h) behind the simulator's
// robot base: the robot plugin (build/lib/libevermap_sim_base.so, loaded as
// evermap's plugin loader loads it) drives the robot whose true pose the
// sensor driver renders at; specs must agree; one robot per simulation.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/hwdrivers/CGenericSensor.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/navigation/robot_plugin_abi.h"
#include "evermap/sim/shared_simulation.h"
#include "evermap/sim/sim_sensor.h"
#include "evermap/sim/world.h"
#include "in_source_dir.h"
#include "test_files.h"

namespace evermap::sim {
namespace {

namespace fs = std::filesystem;
using evermap::testing::BinaryDir;
using evermap::testing::SourceDir;

using testing::InSourceDir;

// The plugin, opened as navigation/robot_plugin.h opens it.
class Plugin {
 public:
  Plugin() {
    const std::string path = (BinaryDir() / "lib" / "libevermap_sim_base.so").string();
    handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (!handle_) throw std::runtime_error(dlerror());
    version = reinterpret_cast<int (*)()>(dlsym(handle_, "evermap_robot_plugin_abi_version"));
    create = reinterpret_cast<decltype(create)>(dlsym(handle_, "evermap_create_robot"));
    destroy = reinterpret_cast<decltype(destroy)>(dlsym(handle_, "evermap_destroy_robot"));
  }
  ~Plugin() { dlclose(handle_); }
  int (*version)() = nullptr;
  mrpt::nav::CRobot2NavInterface* (*create)(const char*, const char*, char*, size_t) = nullptr;
  void (*destroy)(mrpt::nav::CRobot2NavInterface*) = nullptr;

 private:
  void* handle_ = nullptr;
};

Pose2 PoseOf(const mrpt::obs::CObservationRobotPose& o) {
  return {o.pose.mean.x(), o.pose.mean.y(), o.pose.mean.yaw()};
}

using SharedSimulationTest = InSourceDir;

TEST_F(SharedSimulationTest, PluginRobotMovesAndTheSensorRendersAtItsTruePose) {
  Plugin plugin;
  ASSERT_NE(plugin.version, nullptr);
  ASSERT_NE(plugin.create, nullptr);
  ASSERT_NE(plugin.destroy, nullptr);
  EXPECT_EQ(plugin.version(), EVERMAP_ROBOT_PLUGIN_ABI_VERSION);

  evermap::testing::TempDir dir;
  const fs::path ini = dir / "robot.ini";
  std::ofstream(ini) << "[robot]\nsimulation = follow\nworld = office\nstart = 2026-11-03T10:00\ntime_factor = 5\n"
                        "start_pose = route\nseed = 5\n";
  std::array<char, 1024> error{};
  mrpt::nav::CRobot2NavInterface* robot = plugin.create(ini.c_str(), "robot", error.data(), error.size());
  ASSERT_NE(robot, nullptr) << error.data();
  const auto simulation = SharedSimulation::Find("follow");
  ASSERT_TRUE(simulation);
  EXPECT_TRUE(simulation->robot_attached());

  // The sensor joins the same simulation and waits for the robot.
  std::unique_ptr<mrpt::hwdrivers::CGenericSensor> sensor(mrpt::hwdrivers::CGenericSensor::createSensor(kSimSensorDriver));
  ASSERT_TRUE(sensor);
  mrpt::config::CConfigFileMemory config(
      "[SIM]\nprocess_rate = 50\nsimulation = follow\nworld = office\ntime_factor = 5\nscenario = robot\n"
      "sensors = panorama,sonar,odometry\npanorama_period_s = 1\nsonar_period_s = 0.5\nodometry_period_s = 0.2\n");
  sensor->loadConfig(config, "SIM");
  sensor->initialize();

  mrpt::math::TPose2D pose0, odo;
  mrpt::math::TTwist2D vel;
  mrpt::system::TTimeStamp stamp0, stamp;
  std::string frame;
  std::vector<Pose2> truth;
  std::vector<Ticks> panoramas;
  std::vector<Ticks> truth_stamps;
  const auto collect = [&] {
    sensor->doProcess();
    for (const auto& [t, object] : sensor->getObservations()) {
      if (auto gt = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(object)) {
        truth.push_back(PoseOf(*gt));
        truth_stamps.push_back(gt->timestamp.time_since_epoch().count());
      }
      if (auto pano = std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(object)) {
        panoramas.push_back(pano->timestamp.time_since_epoch().count());
      }
    }
  };
  collect();  // the robot at rest at its start
  ASSERT_TRUE(robot->getCurrentPoseAndSpeeds(pose0, vel, stamp0, odo, frame));
  mrpt::kinematics::CVehicleVelCmd_DiffDriven forward;
  forward.lin_vel = 0.3;
  forward.ang_vel = 0.0;
  ASSERT_TRUE(robot->changeSpeeds(forward));

  // 8 simulated seconds ahead, then stopped, until the sensor has delivered
  // a few frames (at most one of each per doProcess(), sim_sensor.h; how
  // many fall into the drive depends on the machine's speed).
  bool stopped = false;
  while (!stopped || truth.size() < 5 || panoramas.size() < 3) {
    collect();
    ASSERT_TRUE(robot->getCurrentPoseAndSpeeds(odo, vel, stamp, odo, frame));
    if (!stopped && TicksToSeconds(stamp.time_since_epoch().count() - stamp0.time_since_epoch().count()) > 8.0) {
      ASSERT_TRUE(robot->stop(true));
      stopped = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // The first true pose is the route's start, where the odometry started.
  EXPECT_NEAR(truth.front().x(), pose0.x, 0.05);
  EXPECT_NEAR(truth.front().y(), pose0.y, 0.05);
  // The robot drove straight ahead ~2.4 m; the rendered poses followed it.
  const double driven = std::hypot(truth.back().x() - truth.front().x(), truth.back().y() - truth.front().y());
  EXPECT_GT(driven, 1.5);
  EXPECT_NEAR(std::atan2(truth.back().y() - truth.front().y(), truth.back().x() - truth.front().x()),
              truth.front().z(), 0.1);
  // At rest, the odometry the navigator reads agrees with the rendered
  // true pose (odometry noise only).
  std::this_thread::sleep_for(std::chrono::milliseconds(400));  // 2 simulated s to come to rest
  std::optional<Pose2> rest;
  while (!rest) {
    sensor->doProcess();
    for (const auto& [t, object] : sensor->getObservations()) {
      if (auto gt = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(object)) rest = PoseOf(*gt);
    }
  }
  ASSERT_TRUE(robot->getCurrentPoseAndSpeeds(odo, vel, stamp, odo, frame));
  EXPECT_NEAR(vel.vx, 0.0, 1e-3);
  EXPECT_NEAR(odo.x, rest->x(), 0.2);
  EXPECT_NEAR(odo.y, rest->y(), 0.2);
  EXPECT_GE(std::hypot(rest->x() - truth.front().x(), rest->y() - truth.front().y()), driven - 1e-9);
  for (size_t i = 1; i < truth_stamps.size(); ++i) EXPECT_GT(truth_stamps[i], truth_stamps[i - 1]);
  for (size_t i = 1; i < panoramas.size(); ++i) EXPECT_GT(panoramas[i], panoramas[i - 1]);
  EXPECT_EQ(simulation->robot_collisions(), 0u);

  // Obstacles come in the robot frame, stamped on the simulation's clock.
  mrpt::maps::CSimplePointsMap obstacles;
  EXPECT_TRUE(robot->senseObstacles(obstacles, stamp));
  EXPECT_TRUE(robot->stop(false));

  // One robot per simulation.
  EXPECT_EQ(plugin.create(ini.c_str(), "robot", error.data(), error.size()), nullptr);
  EXPECT_NE(std::string(error.data()).find("simulation \"follow\" already has a robot attached"), std::string::npos)
      << error.data();
  plugin.destroy(robot);
  EXPECT_FALSE(simulation->robot_attached());
}

TEST_F(SharedSimulationTest, ARobotAttachingTakesOverFromTheScenario) {
  std::unique_ptr<mrpt::hwdrivers::CGenericSensor> sensor(mrpt::hwdrivers::CGenericSensor::createSensor(kSimSensorDriver));
  mrpt::config::CConfigFileMemory config(
      "[SIM]\nprocess_rate = 50\nsimulation = takeover\nstart = 2026-11-03T10:00\ntime_factor = 10\n"
      "scenario = route\nsensors = odometry\n");
  sensor->loadConfig(config, "SIM");
  sensor->initialize();
  // A pose away from the route's start, in free space (the first place).
  const auto simulation = SharedSimulation::Find("takeover");
  ASSERT_TRUE(simulation);
  const Place& place = simulation->world().places().front();
  const Pose2 start(place.xy.x(), place.xy.y(), place.yaw);
  auto robot = AttachSharedRobot("takeover", {}, start, 9);
  std::vector<Pose2> truth;
  while (truth.size() < 5) {
    sensor->doProcess();
    for (const auto& [t, object] : sensor->getObservations()) {
      if (auto gt = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(object)) truth.push_back(PoseOf(*gt));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // The robot stands still where it was attached: that is what is rendered.
  EXPECT_NEAR(truth.back().x(), start.x(), 1e-9);
  EXPECT_NEAR(truth.back().y(), start.y(), 1e-9);
}

TEST_F(SharedSimulationTest, ASecondUserMustAgreeWithTheRunningSimulation) {
  SimulationSpec spec;
  spec.time_factor = 5;
  spec.start = ParseIsoUtc("2026-11-03T10:00");
  const auto first = SharedSimulation::Acquire("agree", spec);
  bool created = true;
  EXPECT_EQ(SharedSimulation::Acquire("agree", {}, &created), first);  // unset keys: whatever runs
  EXPECT_FALSE(created);
  SimulationSpec other = spec;
  other.time_factor = 10;
  try {
    SharedSimulation::Acquire("agree", other);
    ADD_FAILURE() << "a different time_factor was accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "simulation \"agree\" runs with time_factor 5, not 10");
  }
  other = spec;
  other.start = ParseIsoUtc("2026-11-04T10:00");
  EXPECT_THROW(SharedSimulation::Acquire("agree", other), ConfigError);
  // The clock runs at time_factor from start.
  const Ticks a = first->Now();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const Ticks b = first->Now();
  EXPECT_GE(a, *spec.start);
  EXPECT_GT(b, a);
}

TEST_F(SharedSimulationTest, RobotSectionIsReadStrictly) {
  // The shipped robot section reads, and a typo names the key.
  const config::IniFile shipped = config::IniFile::Load("ini/sim_robot.ini");
  const SharedRobotOptions o = SharedRobotOptions::FromConfig(shipped.Section("robot"));
  EXPECT_EQ(o.simulation, "office1");
  EXPECT_FALSE(o.start_pose.has_value());
  EXPECT_EQ(o.spec.time_factor.value_or(0), 10.0);
  const config::IniFile bad = config::IniFile::FromString("[robot]\nsimulaton = x\n", "robot.ini");
  try {
    SharedRobotOptions::FromConfig(bad.Section("robot"));
    ADD_FAILURE() << "a typo was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.ini [robot] simulaton: unknown key of the simulated robot base "
                                         "(did you mean \"simulation\"?)"),
              std::string::npos)
        << e.what();
  }
  const config::IniFile pose = config::IniFile::FromString("[robot]\nstart_pose = 1,2\n", "robot.ini");
  EXPECT_THROW(SharedRobotOptions::FromConfig(pose.Section("robot")), ConfigError);
}

}  // namespace
}  // namespace evermap::sim
