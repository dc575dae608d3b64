// `evermap navigate --live live.ini --robot-plugin libmybase.so`: the
// closed-loop navigator on a real (or plugged-in simulated) robot base
// (navigation/robot_plugin.h), with the panoramas of live sensors
// (io/live_panorama_source.h), in wall time (navigation/live_navigation.h).
// Wiring only; navigate_command.cpp declares the options.
#pragma once

#include <string>

#include "app_context.h"

namespace evermap::app {

struct LiveNavigateArgs {
  std::string map;
  std::string route;
  std::string mode;   // empty: [map_localise] mode
  std::string avoid;  // empty: [navigation] avoid
  std::string ini;             // map pipeline and vision sections
  std::string navigation_ini;  // [navigation*]
  std::string live;            // rawlog-grabber INI of the sensors
  std::string record;          // directory of the recording (empty: [global] rawlog_prefix)
  std::string label = "PANO";
  std::string robot_plugin;
  std::string robot_ini;       // empty: the --live file
  std::string robot_section = "robot";
  double max_panorama_age_s = 2.0;
  std::string csv;
  bool json = false;
};

// Exit code 0 only when the robot arrived; SIGINT/SIGTERM stop the robot and
// the sensors, then end the process with 130/143 (io/live_stop_signal.h).
void RunNavigateLive(const LiveNavigateArgs& a, AppContext& ctx);

}  // namespace evermap::app
