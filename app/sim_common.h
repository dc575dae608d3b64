// Shared by the `evermap sim ...` commands: locating and loading the world
// file and the simulator's INI.
#pragma once

#include <string>

#include "evermap/io/rawlog_writer.h"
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
// "x,y,yaw_deg" -> (x, y, yaw in radians), finite, yaw_deg in [-360, 360]
// (whether x, y lie in the world is checked where the world is known:
// sim::Renderer::CheckPose). UsageError naming the text otherwise; `option`
// names the flag in the message (e.g. "--pose").
sim::Pose2 ParsePoseArg(const std::string& text, const std::string& option = "--pose");

// A simulator sink writing every observation to a rawlog.
class RawlogSink : public sim::ObservationSink {
 public:
  explicit RawlogSink(io::RawlogWriter& writer) : writer_(writer) {}
  void Add(const mrpt::obs::CObservation& observation) override;

 private:
  io::RawlogWriter& writer_;
};

}  // namespace evermap::app
