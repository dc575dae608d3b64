#include "evermap/navigation/route_navigator.h"

#include <algorithm>
#include <cmath>

#include <mrpt/math/TPose2D.h>
#include <mrpt/math/TTwist2D.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>
#include <mrpt/obs/CObservationImage.h>

#include "evermap/core/angles.h"
#include "evermap/core/error.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "evermap/vision/observation_view.h"

namespace evermap::navigation {
namespace {

const config::OptionTable<NavigatorOptions>& Table() {
  using config::Range;
  using O = NavigatorOptions;
  static const config::OptionTable<O> table = {
      config::Choice("avoid", &O::avoid, {{"paper", AvoidStrategy::kPaper}, {"ptg", AvoidStrategy::kPtg}}),
      config::Number("speed_mps", &O::speed_mps, Range::OpenClosed(0.0, 5.0)),
      config::Number("goal_speed_mps", &O::goal_speed_mps, Range::OpenClosed(0.0, 5.0)),
      config::Number("max_run_s", &O::max_run_s, Range::OpenClosed(0.0, 86400.0)),
      config::Number("control_period_s", &O::control_period_s, Range::Closed(0.001, 1.0)),
  };
  return table;
}

// Odometry kept for interpolation at a panorama's capture time.
constexpr double kOdometryHistoryS = 5.0;

}  // namespace

NavigatorOptions NavigatorOptions::FromConfig(const config::IniSection& section) {
  return config::ReadOptions(section, Table());
}

std::optional<std::string> NavigatorOptions::Validate() const {
  return config::ValidateOptions(*this, Table()).Error();
}

const char* AvoidStrategyName(AvoidStrategy strategy) {
  return strategy == AvoidStrategy::kPaper ? "paper" : "ptg";
}

std::optional<AvoidStrategy> ParseAvoidStrategy(std::string_view name) {
  if (name == "paper") return AvoidStrategy::kPaper;
  if (name == "ptg") return AvoidStrategy::kPtg;
  return std::nullopt;
}

const char* RunOutcomeName(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kRunning: return "running";
    case RunOutcome::kArrived: return "arrived";
    case RunOutcome::kLost: return "lost";
    case RunOutcome::kTimeout: return "timeout";
    case RunOutcome::kRobotFailure: return "robot_failure";
  }
  return "?";
}

RouteNavigator::RouteNavigator(std::unique_ptr<RouteGuide> guide, std::unique_ptr<DriveStrategy> strategy,
                               vision::EquirectCamera camera, const vision::FeatureOptions& features,
                               NavigatorOptions options)
    : guide_(std::move(guide)),
      strategy_(std::move(strategy)),
      camera_(std::move(camera)),
      extractor_(features),
      options_(options) {
  if (auto e = options_.Validate()) throw ConfigError("[navigation] " + *e);
  goal_.speed_mps = 0.0;
}

RouteNavigator::~RouteNavigator() = default;

std::optional<Pose2D> RouteNavigator::OdometryAt(double t_s) const {
  if (odometry_.empty()) return std::nullopt;
  if (t_s >= odometry_.back().first) return odometry_.back().second;
  if (t_s <= odometry_.front().first) return odometry_.front().second;
  for (size_t i = 1; i < odometry_.size(); ++i) {
    const auto& [t1, p1] = odometry_[i];
    if (t1 < t_s) continue;
    const auto& [t0, p0] = odometry_[i - 1];
    const double f = t1 > t0 ? (t_s - t0) / (t1 - t0) : 1.0;
    return Pose2D{p0.x + f * (p1.x - p0.x), p0.y + f * (p1.y - p0.y),
                  WrapToPi(p0.yaw + f * WrapToPi(p1.yaw - p0.yaw))};
  }
  return odometry_.back().second;
}

NavigatorStep RouteNavigator::Step(mrpt::nav::CRobot2NavInterface& robot, io::PanoramaSource& panoramas) {
  NavigatorStep step;
  step.outcome = outcome_;
  mrpt::math::TPose2D pose, odometry;
  mrpt::math::TTwist2D velocity;
  mrpt::system::TTimeStamp stamp;
  std::string frame;
  if (outcome_ != RunOutcome::kRunning) return step;
  if (!robot.getCurrentPoseAndSpeeds(pose, velocity, stamp, odometry, frame)) {
    robot.stop(true);
    outcome_ = step.outcome = RunOutcome::kRobotFailure;
    reason_ = "the robot interface gave no pose";
    return step;
  }
  const double now_s = mrpt::Clock::toDouble(stamp);
  if (!start_s_) start_s_ = now_s;
  step.time_s = now_s - *start_s_;
  step.odometry = Pose2D{pose.x, pose.y, pose.phi};
  odometry_.emplace_back(now_s, step.odometry);
  while (odometry_.size() > 2 && odometry_.front().first < now_s - kOdometryHistoryS) odometry_.pop_front();

  if (step.time_s > options_.max_run_s) {
    strategy_->Halt(robot);
    outcome_ = step.outcome = RunOutcome::kTimeout;
    reason_ = "the route was not completed within max_run_s";
    return step;
  }

  if (const std::optional<io::Panorama> pano = panoramas.Latest(); pano && pano->sequence != last_sequence_) {
    last_sequence_ = pano->sequence;
    const double captured_s = mrpt::Clock::toDouble(pano->image->timestamp);
    const Pose2D at_capture = OdometryAt(captured_s).value_or(step.odometry);
    vision::SphericalView view = vision::ViewFromObservation(*pano->image, camera_, extractor_);
    GuideSample sample = guide_->Update(pano->stamp, at_capture, view);
    step.keyframe = map::Keyframe{pano->stamp, at_capture, std::move(view)};
    if (sample.state == GuideState::kFollowing) {
      goal_.heading_rad = sample.desired_odom_rad;
      goal_.heading_stamp_s = captured_s;
      goal_.speed_mps = guide_->approaching_goal() ? std::min(options_.speed_mps, options_.goal_speed_mps)
                                                   : options_.speed_mps;
    }
    step.sample = std::move(sample);
  }

  switch (guide_->state()) {
    case GuideState::kLocalising: robot.stop(false); return step;
    case GuideState::kArrived:
      strategy_->Halt(robot);
      outcome_ = step.outcome = RunOutcome::kArrived;
      return step;
    case GuideState::kLost:
      strategy_->Halt(robot);
      outcome_ = step.outcome = RunOutcome::kLost;
      reason_ = step.sample ? step.sample->reason : "lost";
      return step;
    case GuideState::kFollowing: break;
  }
  step.drive = strategy_->Step(robot, goal_);
  if (step.drive.manoeuvre_started) ++manoeuvres_;
  if (step.drive.failed) {
    strategy_->Halt(robot);
    outcome_ = step.outcome = RunOutcome::kRobotFailure;
    reason_ = std::string("the drive strategy failed (") + step.drive.event + ")";
  }
  return step;
}

}  // namespace evermap::navigation
