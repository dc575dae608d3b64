// The simulator as an MRPT hardware driver: the CGenericSensor class
// CEvermapSimSensor (MRPT's DEFINE_GENERIC_SENSOR), which streams the
// simulated office's panorama, RGB-D, sonar, laser and odometry in real or
// accelerated time, so `evermap live` and `rawlog-grabber -p
// libevermap_sim_sensor.so` run without hardware.
//
// What it streams. Unless a robot base is attached to its simulation
// (shared_simulation.h), the driver runs one of `evermap sim record`'s
// scenarios (recorder.h: teach, route, patrol) on a background thread,
// through the same recorder and observation builders, paced so that an
// observation stamped t is handed out once the simulation's clock (start +
// time_factor x wall time) has reached t. When a robot base is attached
// (at any time; with scenario = robot the driver waits for one), the
// scenario stops and the driver senses at that robot's true pose at every
// doProcess(): ground truth and odometry, sonar, laser (DriveLog's periods),
// panorama and RGB-D on their periods, on the robot's clock - so at most one
// frame of each sensor per doProcess(): set process_rate >= time_factor /
// the shortest period.
// doProcess() appends the observations due by now (appendObservation). A
// finished scenario ends the driver: doProcess() throws "the simulated
// route scenario ended after N observations" (as MRPT's CCameraSensor
// throws "Reached end index."), which ends the sensor in `evermap live` and
// rawlog-grabber.
//
// Ground truth (CObservationRobotPose GROUND_TRUTH, CObservationComment
// GROUND_TRUTH_PLACE in patrol) is emitted as the recorder emits it (key
// ground_truth); evermap's sources keep it from the pipelines
// (io/observation_source.h rule 2).
//
// Keys of the sensor section (strict: anything else, a malformed value or a
// value out of range is an error naming the key):
//   driver, process_rate, max_queue_len, grab_decimation, sensorLabel
//                        MRPT's common keys (sensorLabel: the driver's own
//                        label, default SIM; observations carry the labels below)
//   simulation = default the shared simulation (shared_simulation.h) to join
//   world      = office  world file, or name N for ini/worlds/N.ini
//   sim_ini    =         the [sim_*] rig / recorder sections; empty: ini/sim.ini's built-in values
//   start      = now     simulated start, ISO-8601 UTC (2026-11-03T10:00) or now
//   time_factor = 1      simulated seconds per wall second, (0, 1000]
//   scenario   = route   teach | route | patrol | robot (only at an attached robot)
//   days       = 1       days of the route / patrol scenario, 1..400 (teach: 1)
//   seed       = 1       the recorder's seed (sensor noise, patrol offsets)
//   sensors    =         comma list of panorama, rgbd, sonar, laser, odometry;
//                        empty: every one with a period > 0 (laser: when [sim_laser] enabled)
//   ground_truth = true  emit the GROUND_TRUTH* observations
//   panorama_period_s, rgbd_period_s, sonar_period_s, laser_period_s, odometry_period_s
//                        periods (simulated s) in teach / route / robot;
//                        default: sim_ini's [sim_record]; patrol renders
//                        panorama and RGB-D at each visit
//   panorama_label, rgbd_label, sonar_label, laser_label, odometry_label
//                        observation labels; default: the rig's (PANO, RGBD, SONAR, LASER, ODOMETRY)
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "evermap/sim/shared_simulation.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::sim {

// The class name to give as `driver = ` in a rawlog-grabber INI.
inline constexpr const char* kSimSensorDriver = "CEvermapSimSensor";

// Registers CEvermapSimSensor with MRPT's driver factory
// (CGenericSensor::createSensor). Idempotent, thread-safe enough to call
// from main() before any sensor is created. Programs linking evermap_sim
// call it explicitly (static linking with --as-needed drops registration
// side effects); the rawlog-grabber plugin calls it when it is loaded.
void RegisterSimSensorDriver();

enum class SimSensorScenario { kTeach, kRoute, kPatrol, kRobot };

struct SimSensorSet {
  bool panorama = false, rgbd = false, sonar = false, laser = false, odometry = false;
};

struct SimSensorOptions {
  std::string label = "SIM";  // sensorLabel
  std::string simulation = kDefaultSimulation;
  SimulationSpec spec;
  SimSensorScenario scenario = SimSensorScenario::kRoute;
  int days = 1;
  std::uint64_t seed = 1;
  std::optional<SimSensorSet> sensors;  // nullopt: every sensor with a period > 0
  bool ground_truth = true;
  std::optional<double> panorama_period_s, rgbd_period_s, sonar_period_s, laser_period_s, odometry_period_s;
  std::optional<std::string> panorama_label, rgbd_label, sonar_label, laser_label, odometry_label;

  // Reads every key above from `s`, which must hold nothing else (MRPT's
  // common keys included); ConfigError naming the key otherwise.
  static SimSensorOptions FromConfig(const config::IniSection& s);
};

// What the driver records with: `simulation`'s rig and [sim_record] with
// the options' periods, labels, seed and sensor selection applied (a
// disabled sensor gets period 0). ConfigError when a selected sensor has
// period 0 in teach / route / robot, or the laser is selected while
// [sim_laser] is disabled.
struct SimSensorPlan {
  RigOptions rig;
  RecordOptions record;
  SimSensorSet sensors;
};
SimSensorPlan PlanSimSensor(const SimSensorOptions& options, const RigOptions& rig, const RecordOptions& record);

}  // namespace evermap::sim
