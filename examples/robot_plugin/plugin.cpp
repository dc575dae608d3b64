// The three functions evermap looks up in the plugin
// (evermap/navigation/robot_plugin_abi.h). No exception may leave them.
#include <cstdio>
#include <exception>
#include <memory>

#include "evermap/navigation/robot_plugin_abi.h"
#include "loopback_link.h"
#include "my_base_robot.h"
#include "serial_link.h"

namespace {

void WriteError(char* error, size_t error_size, const char* message) {
  if (error != nullptr && error_size > 0) std::snprintf(error, error_size, "%s", message);
}

}  // namespace

extern "C" int evermap_robot_plugin_abi_version() { return EVERMAP_ROBOT_PLUGIN_ABI_VERSION; }

extern "C" mrpt::nav::CRobot2NavInterface* evermap_create_robot(const char* ini_file, const char* section, char* error,
                                                                size_t error_size) {
  try {
    my_robot_base::BaseOptions options = my_robot_base::BaseOptions::Load(ini_file, section);
    std::unique_ptr<my_robot_base::BaseLink> link;
    if (options.link == "loopback") {
      link = std::make_unique<my_robot_base::LoopbackLink>(options.command_timeout_s);
    } else {
      link = std::make_unique<my_robot_base::SerialLink>(options.device, options.baud_rate);
    }
    return new my_robot_base::MyBaseRobot(std::move(options), std::move(link));
  } catch (const std::exception& e) {
    WriteError(error, error_size, e.what());
  } catch (...) {
    WriteError(error, error_size, "unknown error");
  }
  return nullptr;
}

extern "C" void evermap_destroy_robot(mrpt::nav::CRobot2NavInterface* robot) {
  try {
    delete robot;  // ~MyBaseRobot stops the base, then the link closes it
  } catch (...) {
  }
}
