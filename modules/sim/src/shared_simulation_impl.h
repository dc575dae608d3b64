// The state behind SharedSimulation (shared_simulation.h), for the registry
// (shared_simulation.cpp) and the robot base (shared_simulation_robot.cpp).
// Private to the sim module.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "evermap/sim/environment.h"
#include "evermap/sim/nav_interface.h"
#include "evermap/sim/robot.h"
#include "evermap/sim/shared_simulation.h"
#include "evermap/sim/world.h"

namespace evermap::sim {

struct SharedSimulation::Impl {
  Impl(std::string name_, std::string world_path_, World world_, std::string sim_ini_, RigOptions rig_,
       RecordOptions record_, Ticks start_, double time_factor_);

  // Simulated time (see shared_simulation.h "Time").
  Ticks Now() const;
  // Steps the attached robot up to Now(); call with `mutex` held.
  void AdvanceLocked();

  const std::string name;
  const std::string world_path;
  const World world;
  const std::string sim_ini;
  const RigOptions rig;
  const RecordOptions record;
  const Ticks start;
  const double time_factor;
  const std::chrono::steady_clock::time_point origin;

  mutable std::mutex mutex;  // guards everything below
  Environment environment;
  std::unique_ptr<SimRobot> robot;
  std::unique_ptr<SimNavInterface> nav;
  std::uint64_t robot_generation = 0;  // robots attached so far
};

}  // namespace evermap::sim
