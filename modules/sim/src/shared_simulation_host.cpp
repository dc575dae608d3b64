// The host side of the simulator's robot-base plugin
// (shared_simulation_host.h).
#include "evermap/sim/shared_simulation_host.h"

#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <string>

#include "evermap/sim/shared_simulation.h"

namespace {

void WriteError(const std::string& message, char* error, size_t error_size) {
  if (error == nullptr || error_size == 0) return;
  std::string line = message.substr(0, message.find('\n'));
  const size_t n = std::min(line.size(), error_size - 1);
  std::memcpy(error, line.data(), n);
  error[n] = '\0';
}

}  // namespace

extern "C" mrpt::nav::CRobot2NavInterface* evermap_sim_host_create_robot(const char* ini_file, const char* section,
                                                                        char* error, size_t error_size) {
  try {
    if (ini_file == nullptr || section == nullptr) throw std::invalid_argument("null ini_file or section");
    return evermap::sim::AttachSharedRobotFromIni(ini_file, section).release();
  } catch (const std::exception& e) {
    WriteError(e.what(), error, error_size);
  } catch (...) {
    WriteError("unknown exception", error, error_size);
  }
  return nullptr;
}

extern "C" void evermap_sim_host_destroy_robot(mrpt::nav::CRobot2NavInterface* robot) {
  try {
    if (robot != nullptr) robot->stop(true);
  } catch (...) {
    // Destroying must not throw (robot_plugin_abi.h); the robot goes anyway.
  }
  delete robot;
}
