// Loads a robot-base plugin (robot_plugin_abi.h, the contract a plugin
// implements) and owns the robot it creates.
//
//  1. The constructor opens the file: `path` is a file path (relative to the
//     working directory or absolute; the dynamic linker's search path is not
//     used, so "libmybase.so" means ./libmybase.so). It must exist, dlopen()
//     (RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE, below) must succeed, the three
//     functions must be exported, and evermap_robot_plugin_abi_version() must
//     return EVERMAP_ROBOT_PLUGIN_ABI_VERSION.
//  2. CreateRobot() calls evermap_create_robot once; a null result is an
//     error carrying the plugin's message.
//  3. The destructor calls evermap_destroy_robot (if a robot was created),
//     then dlclose().
// Every failure is a ConfigError whose message starts with
// "robot plugin <path>: " and says what is missing or wrong (the dynamic
// linker's dlerror() text, the symbol, the version found and expected, the
// plugin's own message). Nothing is left loaded after a failed constructor.
//
// Why these dlopen flags. RTLD_NOW: an unresolved symbol fails at load with
// dlerror() naming it, not later in the control loop. RTLD_LOCAL: the
// plugin's own symbols (e.g. a statically linked copy of a library evermap
// also has) do not interpose on evermap's or on later plugins'. MRPT's class
// registries (mrpt::rtti, CGenericSensor's driver list) live in MRPT's shared
// libraries, which the process has already loaded and which the plugin binds
// to, so they are shared without RTLD_GLOBAL. RTLD_NODELETE: a plugin may
// register classes into those registries from static initialisers (e.g. a
// CGenericSensor driver through DEFINE_GENERIC_SENSOR); the registries keep
// pointers into the plugin, so its code and data must stay mapped after
// dlclose().
//
// Use from one thread (robot_plugin_abi.h, "Threading").
#pragma once

#include <memory>
#include <string>

namespace mrpt::nav {
class CRobot2NavInterface;
}

namespace evermap::navigation {

class RobotPlugin {
 public:
  explicit RobotPlugin(std::string path);
  ~RobotPlugin();
  RobotPlugin(const RobotPlugin&) = delete;
  RobotPlugin& operator=(const RobotPlugin&) = delete;

  const std::string& path() const { return path_; }
  int abi_version() const { return abi_version_; }

  // `ini_file` and `section` are passed to the plugin as they are. Called at
  // most once (std::logic_error otherwise).
  mrpt::nav::CRobot2NavInterface& CreateRobot(const std::string& ini_file, const std::string& section);
  // Null before CreateRobot().
  mrpt::nav::CRobot2NavInterface* robot() const { return robot_; }

 private:
  struct Symbols;

  std::string path_;
  void* handle_ = nullptr;
  std::unique_ptr<Symbols> symbols_;
  int abi_version_ = 0;
  mrpt::nav::CRobot2NavInterface* robot_ = nullptr;
  bool created_ = false;
};

}  // namespace evermap::navigation
