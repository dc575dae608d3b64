// Shared by the `evermap sim ...` commands: locating and loading the world
// file and the simulator's INI.
#pragma once

#include <string>

#include "evermap/sim/recorder.h"
#include "evermap/sim/rig_options.h"
#include "evermap/sim/world.h"

namespace evermap::app {

struct SimConfig {
  sim::RigOptions rig;
  sim::RecordOptions record;
};

// `--world` takes a path, or a bare name N meaning ini/worlds/N.ini.
sim::World LoadWorldArg(const std::string& world);
// In-code defaults when `ini_path` is empty; otherwise the [sim_*] sections
// of the file, read strictly.
SimConfig LoadSimConfig(const std::string& ini_path);
// "x,y,yaw_deg" -> (x, y, yaw in radians). UsageError naming the text otherwise.
sim::Pose2 ParsePoseArg(const std::string& text);

}  // namespace evermap::app
