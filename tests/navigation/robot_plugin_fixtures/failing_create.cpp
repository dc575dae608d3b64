// A plugin whose base cannot be reached: create fails with a message, or
// (section "throw") breaks the contract by throwing, or (section "silent")
// fails without a message.
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "evermap/navigation/robot_plugin_abi.h"

extern "C" int evermap_robot_plugin_abi_version() { return EVERMAP_ROBOT_PLUGIN_ABI_VERSION; }
extern "C" mrpt::nav::CRobot2NavInterface* evermap_create_robot(const char* ini_file, const char* section, char* error,
                                                                size_t error_size) {
  if (std::strcmp(section, "throw") == 0) throw std::runtime_error("fixture exception");
  if (std::strcmp(section, "silent") == 0) return nullptr;
  std::snprintf(error, error_size, "%s [%s] device = /dev/fixture0: no base answers", ini_file, section);
  return nullptr;
}
extern "C" void evermap_destroy_robot(mrpt::nav::CRobot2NavInterface*) {}
