#include "source_arg.h"

#include "evermap/core/error.h"

namespace evermap::app {

void AddRawlogInput(CLI::App& cmd, RawlogInput& input, const std::string& what) {
  cmd.add_option("--rawlog", input.path, what)->required()->type_name("FILE");
  cmd.add_option("--odometry", input.odometry,
                 "Odometry from CObservationOdometry (observations), CActionRobotMovement2D "
                 "increments (actions), or whichever the rawlog carries first (auto)")
      ->check(CLI::IsMember({"auto", "observations", "actions"}))
      ->capture_default_str();
}

io::RawlogSource OpenRawlog(const RawlogInput& input) {
  const auto policy = io::ParseOdometryPolicy(input.odometry);
  if (!policy) throw UsageError("--odometry " + input.odometry + ": expected auto, observations or actions");
  io::RawlogSource source(input.path);
  source.set_odometry_policy(*policy);
  return source;
}

}  // namespace evermap::app
