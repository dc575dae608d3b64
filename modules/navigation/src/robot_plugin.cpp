#include "evermap/navigation/robot_plugin.h"

#include <dlfcn.h>

#include <array>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "evermap/core/error.h"
#include "evermap/core/text.h"
#include "evermap/navigation/robot_plugin_abi.h"

namespace evermap::navigation {
namespace {

using AbiVersionFn = int (*)();
using CreateFn = mrpt::nav::CRobot2NavInterface* (*)(const char*, const char*, char*, size_t);
using DestroyFn = void (*)(mrpt::nav::CRobot2NavInterface*);

// What evermap passes as error_size (robot_plugin_abi.h).
constexpr size_t kErrorBytes = 1024;

std::string LastDlError() {
  const char* e = dlerror();
  return e ? Printable(e) : std::string("unknown dynamic linker error");
}

}  // namespace

struct RobotPlugin::Symbols {
  AbiVersionFn abi_version = nullptr;
  CreateFn create = nullptr;
  DestroyFn destroy = nullptr;
};

RobotPlugin::RobotPlugin(std::string path) : path_(std::move(path)), symbols_(std::make_unique<Symbols>()) {
  namespace fs = std::filesystem;
  const std::string prefix = "robot plugin " + Printable(path_) + ": ";
  std::error_code ec;
  if (path_.empty()) throw ConfigError("robot plugin: no file given");
  if (!fs::exists(path_, ec)) throw ConfigError(prefix + "no such file");
  if (!fs::is_regular_file(path_, ec)) throw ConfigError(prefix + "not a regular file");
  // dlopen searches the library path for a name without '/': make it a path.
  const std::string file = path_.find('/') == std::string::npos ? "./" + path_ : path_;

  dlerror();  // clear
  handle_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!handle_) throw ConfigError(prefix + "cannot load it: " + LastDlError());

  std::string missing;
  const auto find = [&](const char* name) -> void* {
    dlerror();
    void* s = dlsym(handle_, name);
    if (!s) missing += std::string(missing.empty() ? "" : ", ") + name;
    return s;
  };
  void* abi = find("evermap_robot_plugin_abi_version");
  void* create = find("evermap_create_robot");
  void* destroy = find("evermap_destroy_robot");
  if (!missing.empty()) {
    dlclose(handle_);
    handle_ = nullptr;
    throw ConfigError(prefix + "not an evermap robot plugin: it does not export " + missing +
                      " (see evermap/navigation/robot_plugin_abi.h; the functions must be extern \"C\")");
  }
  symbols_->abi_version = reinterpret_cast<AbiVersionFn>(abi);
  symbols_->create = reinterpret_cast<CreateFn>(create);
  symbols_->destroy = reinterpret_cast<DestroyFn>(destroy);

  abi_version_ = symbols_->abi_version();
  if (abi_version_ != EVERMAP_ROBOT_PLUGIN_ABI_VERSION) {
    dlclose(handle_);
    handle_ = nullptr;
    throw ConfigError(prefix + "plugin ABI version " + std::to_string(abi_version_) + ", this evermap needs " +
                      std::to_string(EVERMAP_ROBOT_PLUGIN_ABI_VERSION) + " (rebuild the plugin against this "
                      "evermap's robot_plugin_abi.h)");
  }
}

RobotPlugin::~RobotPlugin() {
  if (robot_) {
    try {
      symbols_->destroy(robot_);
    } catch (...) {
      // The contract forbids throwing; nothing sensible is left to do here.
    }
    robot_ = nullptr;
  }
  if (handle_) dlclose(handle_);
}

mrpt::nav::CRobot2NavInterface& RobotPlugin::CreateRobot(const std::string& ini_file, const std::string& section) {
  if (created_) throw std::logic_error("RobotPlugin::CreateRobot called twice");
  created_ = true;
  const std::string prefix = "robot plugin " + Printable(path_) + ": ";
  std::array<char, kErrorBytes> error{};
  mrpt::nav::CRobot2NavInterface* robot = nullptr;
  try {
    robot = symbols_->create(ini_file.c_str(), section.c_str(), error.data(), error.size());
  } catch (const std::exception& e) {
    throw ConfigError(prefix + "evermap_create_robot threw (it must not): " + Printable(e.what()));
  } catch (...) {
    throw ConfigError(prefix + "evermap_create_robot threw (it must not)");
  }
  error.back() = '\0';
  if (!robot) {
    const std::string message(error.data());
    throw ConfigError(prefix + "cannot create the robot from [" + Printable(section) + "] of " + Printable(ini_file) +
                      ": " + (message.empty() ? "the plugin gave no message" : Printable(message)));
  }
  robot_ = robot;
  return *robot_;
}

}  // namespace evermap::navigation
