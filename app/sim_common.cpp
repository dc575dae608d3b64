#include "sim_common.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <mrpt/obs/CObservation.h>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/core/options_file.h"
#include "evermap/io/rawlog_writer.h"

namespace evermap::app {

sim::World LoadWorldArg(const std::string& world) {
  namespace fs = std::filesystem;
  if (!fs::exists(world) && world.find('/') == std::string::npos && fs::path(world).extension().empty()) {
    const std::string named = "ini/worlds/" + world + ".ini";
    if (fs::exists(named)) return sim::World::Load(named);
    throw UsageError("--world " + world + ": no such file, and no " + named + " (run from the evermap "
                     "directory or give the path of a world file)");
  }
  return sim::World::Load(world);
}

SimConfig LoadSimConfig(const std::string& ini_path) {
  SimConfig c;
  config::OptionsFile file(ini_path);
  if (file.ini()) c.rig = sim::RigOptions::FromIni(*file.ini());
  file.Read("sim_record", c.record).Finish();
  return c;
}

sim::Pose2 ParsePoseArg(const std::string& text, const std::string& option) {
  std::vector<double> values;
  if (auto error = config::ParseDoubleList(text, config::Range::Any(), values); error || values.size() != 3) {
    throw UsageError(option + " " + config::QuoteValue(text) + ": expected x,y,yaw_deg (metres, degrees), e.g. 4.5,6,90");
  }
  // x and y are checked against the world where it is known
  // (sim::Renderer::CheckPose: a data error, exit 1).
  if (!(std::abs(values[2]) <= 360.0)) {
    throw UsageError(option + " " + config::QuoteValue(text) + ": expected yaw_deg in [-360, 360]");
  }
  return {values[0], values[1], values[2] * std::numbers::pi / 180.0};
}

void RawlogSink::Add(const mrpt::obs::CObservation& observation) { writer_.Write(observation); }

}  // namespace evermap::app
