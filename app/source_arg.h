// The input of the pipeline commands, declared the same way everywhere:
// `--rawlog FILE` and `--odometry auto|observations|actions`, the odometry
// policy of io/observation_source.h (auto: the first kind the rawlog
// carries - CObservationOdometry poses or CActionRobotMovement2D increments).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "evermap/io/rawlog_source.h"

namespace evermap::app {

struct RawlogInput {
  std::string path;
  std::string odometry = "auto";
};

void AddRawlogInput(CLI::App& cmd, RawlogInput& input, const std::string& what);

// The rawlog as an observation source with the chosen odometry policy.
io::RawlogSource OpenRawlog(const RawlogInput& input);

}  // namespace evermap::app
