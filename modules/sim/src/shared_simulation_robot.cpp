// The simulator's robot base on a shared simulation (shared_simulation.h):
// MRPT's CRobot2NavInterface whose every call first advances the shared
// robot to the simulation's clock, then answers as SimNavInterface does.
#include <mrpt/kinematics/CVehicleVelCmd.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include <cmath>
#include <numbers>
#include <set>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/sim/footprint.h"
#include "evermap/sim/route_follower.h"
#include "shared_simulation_impl.h"

namespace evermap::sim {
namespace {

class SharedRobot final : public mrpt::nav::CRobot2NavInterface {
 public:
  explicit SharedRobot(std::shared_ptr<SharedSimulation> simulation, SharedSimulation::Impl& impl)
      : simulation_(std::move(simulation)), impl_(impl) {}
  ~SharedRobot() override {
    const std::lock_guard lock(impl_.mutex);
    impl_.nav.reset();
    impl_.robot.reset();
  }
  SharedRobot(const SharedRobot&) = delete;
  SharedRobot& operator=(const SharedRobot&) = delete;

  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D& pose, mrpt::math::TTwist2D& velocity_global,
                               mrpt::system::TTimeStamp& timestamp, mrpt::math::TPose2D& odometry,
                               std::string& frame_id) override {
    return Call([&] { return impl_.nav->getCurrentPoseAndSpeeds(pose, velocity_global, timestamp, odometry, frame_id); });
  }
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd& command) override {
    return Call([&] { return impl_.nav->changeSpeeds(command); });
  }
  bool stop(bool is_emergency_stop) override {
    return Call([&] { return impl_.nav->stop(is_emergency_stop); });
  }
  mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override { return impl_.nav->getEmergencyStopCmd(); }
  mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override { return impl_.nav->getStopCmd(); }
  bool senseObstacles(mrpt::maps::CSimplePointsMap& obstacles, mrpt::system::TTimeStamp& timestamp) override {
    return Call([&] { return impl_.nav->senseObstacles(obstacles, timestamp); });
  }
  double getNavigationTime() override {
    double t = 0;
    Call([&] {
      t = impl_.nav->getNavigationTime();
      return true;
    });
    return t;
  }
  void resetNavigationTimer() override {
    Call([&] {
      impl_.nav->resetNavigationTimer();
      return true;
    });
  }
  bool startWatchdog(float period_ms) override { return impl_.nav->startWatchdog(period_ms); }
  bool stopWatchdog() override { return impl_.nav->stopWatchdog(); }

 private:
  template <class F>
  bool Call(F&& f) {
    const std::lock_guard lock(impl_.mutex);
    impl_.AdvanceLocked();
    return f();
  }

  std::shared_ptr<SharedSimulation> simulation_;  // keeps impl_ alive
  SharedSimulation::Impl& impl_;
};

}  // namespace

// Defined here (not in shared_simulation.cpp) because only the robot base
// creates robots; it needs the simulation's private state.
std::unique_ptr<mrpt::nav::CRobot2NavInterface> AttachSharedRobot(const std::string& name,
                                                                  const SimulationSpec& spec,
                                                                  const Pose2& start_pose, std::uint64_t seed) {
  std::shared_ptr<SharedSimulation> simulation = SharedSimulation::Acquire(name, spec);
  SharedSimulation::Impl& impl = *simulation->impl_;  // a friend: the one place that adds a robot
  const std::lock_guard lock(impl.mutex);
  if (impl.nav) throw ConfigError("simulation \"" + name + "\" already has a robot attached (one robot per simulation)");
  if (!std::isfinite(start_pose.x()) || !std::isfinite(start_pose.y()) || !std::isfinite(start_pose.z())) {
    throw ConfigError("simulation \"" + name + "\": the robot's start pose is not finite");
  }
  const Ticks now = impl.Now();
  if (auto hit = FirstOverlap(impl.environment.ObstaclesAt(now), start_pose.head<2>(), impl.rig.robot.radius_m)) {
    throw ConfigError("simulation \"" + name + "\": the robot's start pose (" + config::FormatNumber(start_pose.x()) +
                      ", " + config::FormatNumber(start_pose.y()) + ") overlaps " + impl.world.ObjectName(hit->object_id));
  }
  impl.robot = std::make_unique<SimRobot>(impl.rig.robot, impl.rig.odometry, start_pose, seed);
  impl.nav = std::make_unique<SimNavInterface>(*impl.robot, impl.environment, impl.rig, now, seed ^ 0x5eedULL,
                                               SimNavInterface::ClockUse::kOwn);
  ++impl.robot_generation;
  return std::make_unique<SharedRobot>(std::move(simulation), impl);
}

SharedRobotOptions SharedRobotOptions::FromConfig(const config::IniSection& s) {
  static const std::set<std::string> kKeys = {"simulation", "world", "sim_ini", "start", "time_factor",
                                              "start_pose", "seed", "rawlog-grabber-ignore"};
  for (const std::string& key : s.Keys()) {
    if (kKeys.count(key)) continue;
    std::string msg = s.Where(key) + ": unknown key of the simulated robot base";
    if (auto near = config::SuggestName(key, std::vector<std::string>(kKeys.begin(), kKeys.end()))) {
      msg += " (did you mean \"" + *near + "\"?)";
    }
    throw ConfigError(msg + "; keys: simulation, world, sim_ini, start, time_factor, start_pose, seed, "
                            "rawlog-grabber-ignore");
  }
  // The section may sit in the --live rawlog-grabber file, marked so that
  // the grabber does not take it for a sensor.
  (void)s.GetBool("rawlog-grabber-ignore", false);
  SharedRobotOptions o;
  o.simulation = s.GetString("simulation", o.simulation);
  if (o.simulation.empty()) throw ConfigError(s.Where("simulation") + " is empty: expected a simulation name");
  o.spec = SimulationSpec::FromConfig(s);
  const std::string pose = s.GetString("start_pose", "route");
  if (pose != "route") {
    std::vector<double> v;
    if (config::ParseDoubleList(pose, config::Range::Any(), v) || v.size() != 3 || !(std::abs(v[2]) <= 360.0)) {
      throw ConfigError(s.Where("start_pose") + " = " + config::QuoteValue(pose) +
                        ": expected route, or x_m,y_m,yaw_deg with yaw_deg in [-360, 360]");
    }
    o.start_pose = Pose2(v[0], v[1], v[2] * std::numbers::pi / 180.0);
  }
  o.seed = static_cast<std::uint64_t>(s.GetInt("seed", 1, config::Range::Closed(0, 9.0e15)));
  return o;
}

std::unique_ptr<mrpt::nav::CRobot2NavInterface> AttachSharedRobotFromIni(const std::string& ini_file,
                                                                         const std::string& section) {
  const config::IniFile ini = config::IniFile::Load(ini_file);
  if (!ini.HasSection(section)) throw ConfigError(ini_file + ": no section [" + section + "] for the simulated robot base");
  const SharedRobotOptions o = SharedRobotOptions::FromConfig(ini.Section(section));
  if (o.start_pose) return AttachSharedRobot(o.simulation, o.spec, *o.start_pose, o.seed);
  // The route loop's start, where the teach and route scenarios start.
  const std::shared_ptr<SharedSimulation> simulation = SharedSimulation::Acquire(o.simulation, o.spec);
  std::vector<Eigen::Vector2d> loop;
  for (const RouteNode& node : simulation->world().route()) loop.push_back(node.xy);
  if (loop.size() < 2) throw ConfigError(simulation->world_path() + ": the route needs at least 2 nodes");
  const Pose2 start = RouteFollower(loop, simulation->record().lookahead_m).StartPose();
  return AttachSharedRobot(o.simulation, o.spec, start, o.seed);
}

}  // namespace evermap::sim
