// One simulated office shared by everything in a process that simulates it:
// the simulator's sensor driver (sim_sensor.h, CEvermapSimSensor) and the
// simulator's robot base (plugins/sim_base, evermap_create_robot), so that
// the sensors render what the robot driven by a navigator sees.
//
// A process-wide registry (mutex-protected) maps a name (INI key
// `simulation`, default "default") to a SharedSimulation: the World, one
// Environment (renderer and footprint at the current time), and at most one
// attached robot (SimRobot behind SimNavInterface, ClockUse::kOwn, so
// MRPT's process-wide clock is left alone).
//
// Time. The simulation has its own clock: simulated now = start +
// time_factor x (wall time since the simulation was created), on the steady
// clock. Nothing steps the robot in the background: every access through
// WithRobot() or the robot's CRobot2NavInterface first advances the robot
// by whole simulation steps (RobotOptions::step_s) up to simulated now,
// holding the last command, as a real base holds its last command between
// two control calls.
//
// Sharing rules. Acquire(name, spec) creates the simulation from `spec` on
// first use (keys the spec leaves unset take their defaults) and returns the
// existing one afterwards; a later spec that sets a key to another value
// than the running simulation's is a ConfigError naming the key and both
// values. The registry keeps only weak references: the simulation ends when
// its last user lets go. The registry of a process is the one in the
// evermap_sim code linked into its executable; plugins reach it through the
// host functions of shared_simulation_host.h, never through a copy of their
// own.
//
// Thread safety: every member is safe to call from any thread; WithRobot's
// function runs under the simulation's lock (keep it short: one sensor
// frame).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "evermap/core/time.h"
#include "evermap/sim/odometry_noise.h"
#include "evermap/sim/recorder.h"
#include "evermap/sim/rig_options.h"

namespace mrpt::nav {
class CRobot2NavInterface;
}
namespace evermap::config {
class IniSection;
}

namespace evermap::sim {

class Environment;
class SimRobot;
class World;

inline constexpr const char* kDefaultSimulation = "default";
inline constexpr const char* kDefaultWorld = "office";

// What defines a simulation. Unset fields take the defaults when the
// simulation is created, and are not compared when joining one.
struct SimulationSpec {
  std::optional<std::string> world;    // file, or name N for ini/worlds/N.ini; default "office"
  std::optional<std::string> sim_ini;  // [sim_*] sections; "" (default) = built-in values of ini/sim.ini
  std::optional<Ticks> start;          // simulated time at creation; default: the wall clock then
  std::optional<double> time_factor;   // simulated seconds per wall second, (0, 1000]; default 1

  // Reads the keys world, sim_ini, start (ISO-8601 UTC, or "now") and
  // time_factor of `s` (each optional), strictly.
  static SimulationSpec FromConfig(const config::IniSection& s);
};

// `world` as a file path, or a bare name N meaning ini/worlds/N.ini relative
// to the working directory (as `evermap sim record --world`). ConfigError
// naming `where` if neither exists.
std::string ResolveWorldPath(const std::string& world, const std::string& where);

class SharedSimulation {
 public:
  // The simulation called `name`, created from `spec` if none runs (loads
  // the world and the sim INI: ConfigError on any problem), else the running
  // one after checking `spec` against it. `created` (may be null) tells
  // which.
  static std::shared_ptr<SharedSimulation> Acquire(const std::string& name, const SimulationSpec& spec,
                                                   bool* created = nullptr);
  // The running simulation called `name`, or null.
  static std::shared_ptr<SharedSimulation> Find(const std::string& name);

  ~SharedSimulation();
  SharedSimulation(const SharedSimulation&) = delete;
  SharedSimulation& operator=(const SharedSimulation&) = delete;

  const std::string& name() const;
  const World& world() const;
  const std::string& world_path() const;
  const RigOptions& rig() const;        // [sim_*] of sim_ini
  const RecordOptions& record() const;  // [sim_record] of sim_ini
  Ticks start() const;
  double time_factor() const;

  // Simulated time now (see "Time").
  Ticks Now() const;
  // Wall time until simulated time `t` (zero if it has passed).
  std::chrono::nanoseconds WallUntil(Ticks t) const;

  bool robot_attached() const;
  // Collisions of the attached robot so far (0 without one).
  size_t robot_collisions() const;

  // The attached robot advanced to Now(), with the environment, handed to
  // `f` under the simulation's lock. False (f not called) without a robot.
  struct RobotView {
    Ticks now;                  // the robot's clock (<= Now(), by less than a step)
    std::uint64_t generation;   // 1 for the first robot attached, 2 for the next, ...
    SimRobot& robot;
    Environment& environment;
  };
  bool WithRobot(const std::function<void(RobotView&)>& f);

  struct Impl;  // shared_simulation_impl.h

 private:
  friend std::unique_ptr<mrpt::nav::CRobot2NavInterface> AttachSharedRobot(const std::string&,
                                                                           const SimulationSpec&, const Pose2&,
                                                                           std::uint64_t);
  explicit SharedSimulation(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The robot base of the simulator: attaches a robot at `start_pose` (true
// pose; its odometry starts there too) to the simulation `name` (acquired
// with `spec`, see Acquire) and returns MRPT's interface to it
// (nav_interface.h semantics: odometry pose, sonar/laser obstacles in the
// robot frame, simulated timestamps). Every call advances the simulation to
// its clock first. The robot is detached when the interface is destroyed.
// ConfigError if a robot is attached already or the start pose overlaps an
// obstacle.
std::unique_ptr<mrpt::nav::CRobot2NavInterface> AttachSharedRobot(const std::string& name,
                                                                  const SimulationSpec& spec,
                                                                  const Pose2& start_pose, std::uint64_t seed);

// The robot base's INI section (plugins/sim_base):
//   simulation  = default   ; the SharedSimulation to join
//   world, sim_ini, start, time_factor   ; SimulationSpec (repeat the sensor's values)
//   start_pose  = route     ; "route" (the route loop's start) or x_m,y_m,yaw_deg
//   seed        = 1         ; odometry and range-sensor noise
// Every other key is a ConfigError naming it.
struct SharedRobotOptions {
  std::string simulation = kDefaultSimulation;
  SimulationSpec spec;
  std::optional<Pose2> start_pose;  // nullopt: the route's start
  std::uint64_t seed = 1;
  static SharedRobotOptions FromConfig(const config::IniSection& s);
};

// Reads `section` of `ini_file` (SharedRobotOptions) and attaches the robot.
std::unique_ptr<mrpt::nav::CRobot2NavInterface> AttachSharedRobotFromIni(const std::string& ini_file,
                                                                         const std::string& section);

}  // namespace evermap::sim
