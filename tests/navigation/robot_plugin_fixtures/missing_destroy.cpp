// A plugin that forgot evermap_destroy_robot.
#include "evermap/navigation/robot_plugin_abi.h"

extern "C" int evermap_robot_plugin_abi_version() { return EVERMAP_ROBOT_PLUGIN_ABI_VERSION; }
extern "C" mrpt::nav::CRobot2NavInterface* evermap_create_robot(const char*, const char*, char*, size_t) {
  return nullptr;
}
