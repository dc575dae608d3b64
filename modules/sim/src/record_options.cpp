#include <numbers>

#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/sim/recorder.h"

namespace evermap::sim {

using config::Range;

RecordOptions RecordOptions::FromConfig(const config::IniSection& s) {
  RecordOptions o;
  o.seed = static_cast<std::uint64_t>(s.GetInt("seed", 1, Range::Closed(0, 9.0e15)));
  o.odometry_period_s = s.GetDouble("odometry_period_s", o.odometry_period_s, Range::Closed(0.01, 10));
  o.sonar_period_s = s.GetDouble("sonar_period_s", o.sonar_period_s, Range::Closed(0, 10));
  o.laser_period_s = s.GetDouble("laser_period_s", o.laser_period_s, Range::Closed(0, 10));
  o.panorama_period_s = s.GetDouble("panorama_period_s", o.panorama_period_s, Range::Closed(0, 60));
  o.rgbd_period_s = s.GetDouble("rgbd_period_s", o.rgbd_period_s, Range::Closed(0, 60));
  o.teach_speed_mps = s.GetDouble("teach_speed_mps", o.teach_speed_mps, Range::OpenClosed(0, 2));
  o.route_speed_mps = s.GetDouble("route_speed_mps", o.route_speed_mps, Range::OpenClosed(0, 2));
  o.lookahead_m = s.GetDouble("lookahead_m", o.lookahead_m, Range::Closed(0.1, 5));
  o.teach_wobble_m = s.GetDouble("teach_wobble_m", o.teach_wobble_m, Range::Closed(0, 0.5));
  o.max_run_s = s.GetDouble("max_run_s", o.max_run_s, Range::Closed(1, 86400));
  o.patrol_period_min =
      static_cast<int>(s.GetInt("patrol_period_min", o.patrol_period_min, Range::Closed(1, 1440)));
  o.patrol_offset_m = s.GetDouble("patrol_offset_m", o.patrol_offset_m, Range::Closed(0, 1));
  o.patrol_offset_rad = s.GetAngleDeg("patrol_offset_deg", 5.0, Range::Closed(0, 45));
  o.threads = static_cast<int>(s.GetInt("threads", o.threads, Range::Closed(1, 64)));
  return o;
}

std::optional<std::string> RecordOptions::Validate() const {
  return config::Validator()
      .CheckRange("odometry_period_s", odometry_period_s, Range::Closed(0.01, 10))
      .CheckRange("panorama_period_s", panorama_period_s, Range::Closed(0, 60))
      .CheckRange("teach_speed_mps", teach_speed_mps, Range::OpenClosed(0, 2))
      .CheckRange("route_speed_mps", route_speed_mps, Range::OpenClosed(0, 2))
      .CheckRange("lookahead_m", lookahead_m, Range::Closed(0.1, 5))
      .CheckRange("patrol_period_min", patrol_period_min, Range::Closed(1, 1440))
      .Check(1440 % patrol_period_min == 0, "patrol_period_min", patrol_period_min,
             "must divide a day (1440 minutes)")
      .CheckRange("patrol_offset_rad", patrol_offset_rad, Range::Closed(0, std::numbers::pi / 4))
      .CheckRange("threads", threads, Range::Closed(1, 64))
      .Error();
}

std::optional<Scenario> ParseScenario(const std::string& name) {
  if (name == "teach") return Scenario::kTeach;
  if (name == "route") return Scenario::kRoute;
  if (name == "patrol") return Scenario::kPatrol;
  return std::nullopt;
}

}  // namespace evermap::sim
