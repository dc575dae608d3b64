#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "evermap/sim/recorder.h"

namespace evermap::sim {

using config::Range;

namespace {
const config::OptionTable<RecordOptions>& RecordTable() {
  using O = RecordOptions;
  using config::Number;
  static const config::OptionTable<O> table = {
      config::Integer("seed", &O::seed, Range::Closed(0, 9.0e15)),
      Number("odometry_period_s", &O::odometry_period_s, Range::Closed(0.01, 10)),
      Number("sonar_period_s", &O::sonar_period_s, Range::Closed(0, 10)),
      Number("laser_period_s", &O::laser_period_s, Range::Closed(0, 10)),
      Number("panorama_period_s", &O::panorama_period_s, Range::Closed(0, 60)),
      Number("rgbd_period_s", &O::rgbd_period_s, Range::Closed(0, 60)),
      Number("teach_speed_mps", &O::teach_speed_mps, Range::OpenClosed(0, 2)),
      Number("route_speed_mps", &O::route_speed_mps, Range::OpenClosed(0, 2)),
      Number("lookahead_m", &O::lookahead_m, Range::Closed(0.1, 5)),
      Number("teach_wobble_m", &O::teach_wobble_m, Range::Closed(0, 0.5)),
      Number("max_run_s", &O::max_run_s, Range::Closed(1, 86400)),
      config::Integer("patrol_period_min", &O::patrol_period_min, Range::Closed(1, 1440)),
      Number("patrol_offset_m", &O::patrol_offset_m, Range::Closed(0, 1)),
      config::Angle("patrol_offset_deg", &O::patrol_offset_rad, Range::Closed(0, 45)),
      config::Integer("threads", &O::threads, Range::Closed(1, 64)),
  };
  return table;
}
}  // namespace

RecordOptions RecordOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, RecordTable());
}

std::optional<std::string> RecordOptions::Validate() const {
  return config::ValidateOptions(*this, RecordTable())
      .Check(patrol_period_min > 0 && 1440 % patrol_period_min == 0, "patrol_period_min",
             patrol_period_min, "must divide a day (1440 minutes)")
      .Error();
}

std::optional<Scenario> ParseScenario(const std::string& name) {
  if (name == "teach") return Scenario::kTeach;
  if (name == "route") return Scenario::kRoute;
  if (name == "patrol") return Scenario::kPatrol;
  return std::nullopt;
}

}  // namespace evermap::sim
