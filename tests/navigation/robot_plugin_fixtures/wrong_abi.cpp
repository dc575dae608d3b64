// A plugin built against a future ABI.
#include "evermap/navigation/robot_plugin_abi.h"

extern "C" int evermap_robot_plugin_abi_version() { return 2; }
extern "C" mrpt::nav::CRobot2NavInterface* evermap_create_robot(const char*, const char*, char*, size_t) {
  return nullptr;
}
extern "C" void evermap_destroy_robot(mrpt::nav::CRobot2NavInterface*) {}
