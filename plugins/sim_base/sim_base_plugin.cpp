// libevermap_sim_base.so: the simulator's robot base behind evermap's robot
// plugin ABI (navigation/robot_plugin_abi.h), e.g.
//   evermap navigate --live ini/live_sim.ini --robot-plugin build/lib/libevermap_sim_base.so
//                    --robot-ini ini/sim_robot.ini ...
// The robot must be the one whose sensors the simulator's driver
// (CEvermapSimSensor) renders, so this library carries no simulator of its
// own: it forwards to the shared simulation of the program that loaded it
// (sim/shared_simulation_host.h), which every program linking evermap_sim
// exports. Loaded into a program without the simulator, creating the robot
// fails with a message saying so. The INI section's keys are those of
// sim::SharedRobotOptions (shared_simulation.h).
#include <dlfcn.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "evermap/navigation/robot_plugin_abi.h"
#include "evermap/sim/shared_simulation_host.h"

namespace {

using CreateFn = mrpt::nav::CRobot2NavInterface* (*)(const char*, const char*, char*, size_t);
using DestroyFn = void (*)(mrpt::nav::CRobot2NavInterface*);

struct Host {
  CreateFn create = nullptr;
  DestroyFn destroy = nullptr;
};

Host FindHost() {
  Host host;
  host.create = reinterpret_cast<CreateFn>(dlsym(RTLD_DEFAULT, evermap::sim::kHostCreateRobotSymbol));
  host.destroy = reinterpret_cast<DestroyFn>(dlsym(RTLD_DEFAULT, evermap::sim::kHostDestroyRobotSymbol));
  return host;
}

void WriteError(const std::string& message, char* error, size_t error_size) {
  if (error == nullptr || error_size == 0) return;
  const size_t n = std::min(message.size(), error_size - 1);
  std::memcpy(error, message.data(), n);
  error[n] = '\0';
}

}  // namespace

extern "C" int evermap_robot_plugin_abi_version() { return EVERMAP_ROBOT_PLUGIN_ABI_VERSION; }

extern "C" mrpt::nav::CRobot2NavInterface* evermap_create_robot(const char* ini_file, const char* section,
                                                                char* error, size_t error_size) {
  const Host host = FindHost();
  if (host.create == nullptr || host.destroy == nullptr) {
    WriteError(std::string("this program has no evermap simulator (") + evermap::sim::kHostCreateRobotSymbol +
                   " not found): the simulated robot base only runs inside evermap, next to the "
                   "CEvermapSimSensor driver whose simulation it drives",
               error, error_size);
    return nullptr;
  }
  return host.create(ini_file, section, error, error_size);
}

extern "C" void evermap_destroy_robot(mrpt::nav::CRobot2NavInterface* robot) {
  const Host host = FindHost();
  if (host.destroy != nullptr) host.destroy(robot);
}
