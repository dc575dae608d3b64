// One closed-loop route run in the simulated office, scored against the
// teach run's true path (issue 14): the simulated robot behind MRPT's robot
// interface (sim/nav_interface.h), its panoramic camera at the rig's rate
// (sim/sim_panorama_source.h), evermap's RouteNavigator between them, on
// MRPT's simulated clock.
//
// Loop, every robot step (RobotOptions::step_s) of simulated time: the
// recorder logs what is due (drive_log.h; when a sink is given), the
// navigator steps every control_period_s, the robot moves and collisions are
// counted (a contact that lasts several steps is one collision). The run
// ends when the navigator arrives, is lost, times out or the robot fails.
// Simulated time runs as fast as the CPU allows.
//
// Scoring (navigation/run_metrics.h) uses the TRUE trajectory against the
// teach run's true path; reached_goal means the guide arrived AND the robot
// stopped within goal_radius_m of the last route node's true teach position.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "evermap/eval/taught_path.h"
#include "evermap/map/map_options.h"
#include "evermap/navigation/navigation_config.h"
#include "evermap/navigation/run_metrics.h"
#include "evermap/sim/recorder.h"
#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/features.h"

namespace evermap::eval {

// What the navigator is built from (all but the world).
struct NavigationSetup {
  const map::HybridMap& map;
  const map::PipelineOptions& pipeline;  // localise, matching and pose options of the map
  const vision::EquirectCamera& camera;  // of the map's views
  const vision::FeatureOptions& features;
  const navigation::NavigationConfig& navigation;
};

struct SimNavigationRequest {
  navigation::Route route;
  map::ViewMode mode = map::ViewMode::kAdaptive;
  navigation::AvoidStrategy avoid = navigation::AvoidStrategy::kPaper;
  Ticks start = 0;          // wall-clock time of the run's start (the world's state)
  sim::Pose2 start_pose = sim::Pose2::Zero();  // true pose
  uint64_t seed = 1;        // odometry and sensor noise
  double goal_radius_m = 0.3;
  // Drive MRPT's process-wide simulated clock (sim/nav_interface.h). Only
  // runs with the paper strategy may turn it off, e.g. to run in parallel
  // threads; the PTG strategy (MRPT's navigator) needs it.
  bool drive_mrpt_clock = true;
  // Keep every processed panorama as a keyframe (SimNavigationRun::keyframes).
  bool keep_keyframes = false;
};

// A true start pose near `node` (uniform in a disc of max_offset_m, yaw
// within +-max_yaw_rad), drawn from `seed`: the default start of a run.
sim::Pose2 SeededStartPose(const Pose2D& node, uint64_t seed, double max_offset_m = 0.2,
                           double max_yaw_rad = 0.17453292519943295);

struct DrivenSample {
  double time_s = 0.0;  // since the run's start
  sim::Pose2 truth = sim::Pose2::Zero();
  Pose2D odometry;
  bool avoiding = false;
};

struct SimNavigationRun {
  navigation::RunOutcome outcome = navigation::RunOutcome::kRunning;
  std::string reason;                   // when not arrived
  std::string strategy;                 // "paper" | "ptg"
  std::vector<DrivenSample> trajectory;  // at the control rate
  std::vector<navigation::GuideSample> samples;  // one per processed panorama
  std::vector<sim::Collision> collisions;
  navigation::RunMetrics metrics;       // true trajectory vs the taught true path
  bool reached_goal = false;
  double goal_distance_m = 0.0;         // true distance from the last node's taught position at the end
  uint64_t panoramas = 0;               // captured by the camera
  std::vector<map::Keyframe> keyframes;  // with keep_keyframes: the panoramas the navigator used
};

// `record` (may be null) receives the run as a standard simulator rawlog
// would hold it: ground truth, odometry, sonar, laser, every captured
// panorama. `progress` (may be empty) gets (simulated seconds, route
// nodes reached) at every processed panorama. ConfigError for invalid
// options; the world, map and taught path must outlive the call.
SimNavigationRun RunSimNavigation(const sim::World& world, const sim::RigOptions& rig,
                                  const sim::RecordOptions& record_options, const NavigationSetup& setup,
                                  const TaughtPath& taught, const SimNavigationRequest& request,
                                  sim::ObservationSink* record = nullptr,
                                  const std::function<void(double, size_t)>& progress = {});

}  // namespace evermap::eval
