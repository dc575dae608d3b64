// How a plugin reaches the shared simulations of the process it is loaded
// into (shared_simulation.h). The registry must be the one of the host's
// evermap_sim code, never a copy linked into the plugin, so the host
// exports these two C functions from its executable (modules/sim's CMake
// adds --export-dynamic-symbol for every program linking evermap_sim), and
// the simulator's robot-base plugin (plugins/sim_base) finds them with
// dlsym(RTLD_DEFAULT, kHostCreateRobotSymbol). A process without them (a
// host that does not link the simulator) gets a clear error from the plugin
// instead of a second, disconnected simulation.
//
// Same contract as evermap_create_robot / evermap_destroy_robot of
// navigation/robot_plugin_abi.h: `section` of `ini_file` holds the keys of
// SharedRobotOptions; on failure null is returned and a one-line message is
// written into error[0..error_size); no exception leaves either function.
#pragma once

#include <cstddef>

namespace mrpt::nav {
class CRobot2NavInterface;
}

namespace evermap::sim {
inline constexpr const char* kHostCreateRobotSymbol = "evermap_sim_host_create_robot";
inline constexpr const char* kHostDestroyRobotSymbol = "evermap_sim_host_destroy_robot";
}  // namespace evermap::sim

extern "C" mrpt::nav::CRobot2NavInterface* evermap_sim_host_create_robot(const char* ini_file, const char* section,
                                                                        char* error, size_t error_size);
extern "C" void evermap_sim_host_destroy_robot(mrpt::nav::CRobot2NavInterface* robot);
