#include "base_options.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <vector>

#include <mrpt/config/CConfigFile.h>

namespace my_robot_base {
namespace {

double Number(const std::string& where, const std::string& key, const std::string& text, double min, double max) {
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value) || value < min || value > max) {
    throw std::runtime_error(where + " " + key + " = \"" + text + "\": expected a number in [" +
                             std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return value;
}

}  // namespace

BaseOptions BaseOptions::Load(const std::string& ini_file, const std::string& section) {
  if (!std::filesystem::is_regular_file(ini_file)) throw std::runtime_error(ini_file + ": no such file");
  const mrpt::config::CConfigFile ini(ini_file);
  const std::string where = ini_file + " [" + section + "]";
  if (!ini.sectionExists(section)) throw std::runtime_error(where + ": no such section");

  BaseOptions o;
  std::vector<std::string> keys;
  ini.getAllKeys(section, keys);
  const std::set<std::string> known = {"link",          "device",        "baud_rate",          "max_speed_mps",
                                       "max_turn_rate_rad_s", "command_timeout_s", "rawlog-grabber-ignore"};
  for (const std::string& key : keys) {
    if (!known.count(key)) throw std::runtime_error(where + ": unknown key \"" + key + "\"");
  }
  const auto text = [&](const std::string& key) { return ini.read_string(section, key, "", false); };
  o.link = text("link");
  if (o.link.empty()) throw std::runtime_error(where + ": missing key \"link\" (serial or loopback)");
  if (o.link != "serial" && o.link != "loopback") {
    throw std::runtime_error(where + " link = \"" + o.link + "\": expected serial or loopback");
  }
  if (!text("device").empty()) o.device = text("device");
  if (!text("baud_rate").empty()) o.baud_rate = static_cast<int>(Number(where, "baud_rate", text("baud_rate"), 1, 1e7));
  if (!text("max_speed_mps").empty()) o.max_speed_mps = Number(where, "max_speed_mps", text("max_speed_mps"), 0, 5);
  if (!text("max_turn_rate_rad_s").empty()) {
    o.max_turn_rate_rad_s = Number(where, "max_turn_rate_rad_s", text("max_turn_rate_rad_s"), 0, 10);
  }
  if (!text("command_timeout_s").empty()) {
    o.command_timeout_s = Number(where, "command_timeout_s", text("command_timeout_s"), 0.01, 10);
  }
  return o;
}

}  // namespace my_robot_base
