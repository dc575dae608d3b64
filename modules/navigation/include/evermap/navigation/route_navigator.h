// Visual teach & repeat, closed loop (Dayoub et al. §4.3 and §6): the robot
// re-drives a taught route by visual heading alone, through MRPT's robot
// interface, so the same code drives the simulator and a real robot.
//
// Each control step (Step(), called at the caller's control rate):
//  1. the odometry pose from robot.getCurrentPoseAndSpeeds();
//  2. if the panorama source has a new panorama: its features (the map's
//     camera and feature options) go to the RouteGuide (route_guide.h) with
//     the odometry at the panorama's capture time (interpolated from the
//     recent odometry), which localises, progresses along the route and gives
//     the desired heading in the odometry frame;
//  3. the drive strategy (drive_strategy.h: the paper's sonar rules or MRPT's
//     PTG navigator) steers towards that heading, avoiding what
//     senseObstacles shows.
// The robot stands still while the guide is localising, and is stopped when
// the guide has arrived or is lost, or when the run exceeds max_run_s.
// Inputs are the robot interface and the panorama source only: nothing here
// reads ground truth.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "evermap/io/panorama_source.h"
#include "evermap/map/keyframe.h"
#include "evermap/navigation/drive_strategy.h"
#include "evermap/navigation/route_guide.h"
#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/features.h"

namespace evermap::navigation {

// Which DriveStrategy steers (navigation_config.h builds it).
enum class AvoidStrategy { kPaper, kPtg };
const char* AvoidStrategyName(AvoidStrategy strategy);
// "paper" | "ptg"; nullopt otherwise.
std::optional<AvoidStrategy> ParseAvoidStrategy(std::string_view name);

// [navigation]
struct NavigatorOptions {
  AvoidStrategy avoid = AvoidStrategy::kPaper;  // key avoid = paper | ptg
  double speed_mps = 0.3;         // cruise speed along the route
  double goal_speed_mps = 0.1;    // on the last leg's second half (RouteGuide::approaching_goal)
  double max_run_s = 600.0;       // a run that has not arrived by then stops, failed
  double control_period_s = 0.1;  // how often the robot's loop calls Step() (the caller's rate)
  static NavigatorOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

enum class RunOutcome { kRunning, kArrived, kLost, kTimeout, kRobotFailure };
const char* RunOutcomeName(RunOutcome outcome);

// One control step.
struct NavigatorStep {
  RunOutcome outcome = RunOutcome::kRunning;
  std::optional<GuideSample> sample;  // set when a new panorama was processed
  // ... and that panorama as a keyframe (its view, the odometry at its
  // capture), e.g. for the night's map update without extracting it again.
  std::optional<map::Keyframe> keyframe;
  DriveStepReport drive;
  Pose2D odometry;                    // the interface's pose at this step
  double time_s = 0.0;                // since the first step, on the robot's clock
};

class RouteNavigator {
 public:
  // `strategy` drives the robot; the camera and features must be those the
  // map's views were built with.
  RouteNavigator(std::unique_ptr<RouteGuide> guide, std::unique_ptr<DriveStrategy> strategy,
                 vision::EquirectCamera camera, const vision::FeatureOptions& features,
                 NavigatorOptions options);
  ~RouteNavigator();

  NavigatorStep Step(mrpt::nav::CRobot2NavInterface& robot, io::PanoramaSource& panoramas);

  const RouteGuide& guide() const { return *guide_; }
  const DriveStrategy& strategy() const { return *strategy_; }
  RunOutcome outcome() const { return outcome_; }
  int manoeuvres() const { return manoeuvres_; }
  // Why the run ended when it did not arrive.
  const std::string& reason() const { return reason_; }

 private:
  std::optional<Pose2D> OdometryAt(double t_s) const;

  std::unique_ptr<RouteGuide> guide_;
  std::unique_ptr<DriveStrategy> strategy_;
  vision::EquirectCamera camera_;
  vision::FeatureExtractor extractor_;
  NavigatorOptions options_;
  RunOutcome outcome_ = RunOutcome::kRunning;
  std::string reason_;
  int manoeuvres_ = 0;
  uint64_t last_sequence_ = 0;
  std::optional<double> start_s_;
  std::deque<std::pair<double, Pose2D>> odometry_;  // (robot time s, pose), the last few seconds
  DriveGoal goal_;
};

}  // namespace evermap::navigation
