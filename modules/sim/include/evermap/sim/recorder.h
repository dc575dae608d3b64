// Recording simulated runs as streams of MRPT observations (the scenarios
// of `evermap sim record`):
//   teach  - a scripted operator drives the route loop once, smoothly but not
//            perfectly on the line (the paper's day-1 run);
//   route  - a ground-truth controller drives the loop once a day for N days;
//   patrol - the 8 places are visited every patrol_period_min for N days; at
//            each visit the robot stands near the place with a small random
//            pose offset and records a panorama and an RGB-D frame.
// Each time step emits, in this order: the ground-truth pose
// (CObservationRobotPose, label GROUND_TRUTH), in patrol the place name
// (CObservationComment, label GROUND_TRUTH_PLACE), odometry, sonar, laser,
// panorama, RGB-D. Algorithms must never read the GROUND_TRUTH* labels.
//
// Deterministic: the same world, options, request and seed give the same
// observations, whatever the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/sim/rig_options.h"
#include "evermap/sim/robot.h"
#include "evermap/sim/world.h"

namespace mrpt::obs {
class CObservation;
}

namespace evermap::sim {

struct RecordOptions {
  std::uint64_t seed = 1;
  double odometry_period_s = 0.1;
  double sonar_period_s = 0.2;
  double laser_period_s = 0.1;
  double panorama_period_s = 1.0;  // teach and route
  double rgbd_period_s = 0.0;      // teach and route; 0 = no RGB-D while driving
  double teach_speed_mps = 0.3;
  double route_speed_mps = 0.35;
  double lookahead_m = 0.6;
  double teach_wobble_m = 0.06;    // the operator's sideways deviation (amplitude)
  double max_run_s = 900.0;        // a drive that has not closed the loop by then fails
  int patrol_period_min = 10;
  double patrol_offset_m = 0.15;   // max distance from the place centre
  double patrol_offset_rad = 0.0872664625997165;  // max yaw offset, 5 deg
  int threads = 2;                 // patrol rendering threads
  static RecordOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

enum class Scenario { kTeach, kRoute, kPatrol };
// "teach" | "route" | "patrol"; nullopt otherwise.
std::optional<Scenario> ParseScenario(const std::string& name);

// The longest recording one request may ask for: a year and a month (a
// patrol of 400 days is ~57,600 visits; longer studies chain requests).
inline constexpr int kMaxRecordDays = 400;

struct RecordRequest {
  Scenario scenario = Scenario::kTeach;
  Ticks start = 0;
  int days = 1;  // 1..kMaxRecordDays; teach: must be 1
};

struct RecordSummary {
  std::map<std::string, std::uint64_t> observations_by_label;
  std::uint64_t observations = 0;
  std::vector<Collision> collisions;
  double distance_m = 0.0;  // true distance driven (teach, route)
  int runs = 0;             // drives (teach, route) or visits (patrol)
  Ticks first = 0;
  Ticks last = 0;
};

class ObservationSink {
 public:
  virtual ~ObservationSink() = default;
  virtual void Add(const mrpt::obs::CObservation& observation) = 0;
};

// Records the request into `sink`. `progress` (may be empty) gets the done
// fraction in [0, 1]. A collision stops that drive (the robot halts where
// it hit) and is listed in the summary; the next day's drive still runs.
// Throws DataError if a drive has not closed the loop within max_run_s
// (the caller discards its output), UsageError for an invalid request.
RecordSummary Record(const World& world, const RigOptions& rig, const RecordOptions& options,
                     const RecordRequest& request, ObservationSink& sink,
                     const std::function<void(double)>& progress = {});

}  // namespace evermap::sim
